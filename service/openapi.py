"""``python -m service.openapi [PATH]``: write the API's OpenAPI document (committed as openapi.json)."""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path


def document() -> dict:
    from service.app import create_app
    from service.settings import Settings

    with tempfile.TemporaryDirectory() as tmp:
        return create_app(Settings(data_dir=Path(tmp))).openapi()


def render() -> str:
    return json.dumps(document(), indent=1, sort_keys=True) + "\n"


def main(argv: list[str]) -> int:
    path = Path(argv[0] if argv else "openapi.json")
    path.write_text(render())
    print(f"wrote {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
