"""Schema layer: YAML loading with positions, pydantic models for domains and scenarios, ANDOR import."""
