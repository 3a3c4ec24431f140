"""Optional bearer-token auth. Tokens are stored as sha256 hex digests; a job belongs to the token that
created it; an admin token sees every job. With no tokens configured, auth is off."""

from __future__ import annotations

import hashlib
import hmac
from dataclasses import dataclass

from fastapi import Request

from service.errors import ApiError
from service.store import Job


@dataclass(frozen=True)
class Principal:
    owner: str | None  #: who owns the jobs this caller creates (None: auth is off)
    admin: bool

    def may_see(self, job: Job) -> bool:
        return self.admin or job.owner == self.owner


def hash_token(token: str) -> str:
    return hashlib.sha256(token.encode()).hexdigest()


def _known(digest: str, hashes: list[str]) -> bool:
    return any(hmac.compare_digest(digest, h.lower()) for h in hashes)


async def principal(request: Request) -> Principal:
    # async: a sync dependency would cost every request a hop to the thread pool
    settings = request.app.state.settings
    if not settings.auth_enabled:
        return Principal(owner=None, admin=True)
    header = request.headers.get("authorization", "")
    scheme, _, token = header.partition(" ")
    if scheme.lower() != "bearer" or not token.strip():
        raise ApiError(401, "missing_token", "send Authorization: Bearer <token>")
    digest = hash_token(token.strip())
    admin = _known(digest, settings.admin_token_hashes)
    if not admin and not _known(digest, settings.token_hashes):
        raise ApiError(401, "invalid_token", "the bearer token is not known to this server")
    return Principal(owner=digest[:16], admin=admin)
