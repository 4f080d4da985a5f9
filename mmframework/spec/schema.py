"""The JSON schema of the vehicle spec, generated from the pydantic models so it cannot drift."""

from __future__ import annotations

import json

from .models import VehicleSpec

SCHEMA_ID = "https://mmframework.invalid/schemas/vehicle.schema.json"


def schema_dict() -> dict[str, object]:
    """The schema as a dict; ``$schema`` allows a leading yaml-language-server comment in editors."""
    schema = VehicleSpec.model_json_schema()
    return {"$schema": "https://json-schema.org/draft/2020-12/schema", "$id": SCHEMA_ID, **schema}


def schema_text() -> str:
    """The schema as committed in ``schemas/vehicle.schema.json``."""
    return json.dumps(schema_dict(), indent=2, sort_keys=True) + "\n"
