"""``sparis serve``: run the API with uvicorn (one process; jobs run in spawned children)."""

from __future__ import annotations

import logging

from service.settings import Settings


def serve(settings: Settings) -> None:
    import uvicorn

    from service.app import create_app

    logging.basicConfig(level=logging.INFO, format="%(asctime)s %(name)s %(levelname)s %(message)s")
    app = create_app(settings)
    uvicorn.run(
        app,
        host=settings.host,
        port=settings.port,
        log_level="info",
        access_log=settings.access_log,
        timeout_graceful_shutdown=15,
    )
