"""Walk-and-kick controllers built on placo (no physics imports)."""
