# CLI tests (label cli)
