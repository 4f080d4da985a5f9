"""The JSON schemas of the vehicle spec and of its dataset files, generated from the pydantic models."""

from __future__ import annotations

import json

from .models import DatasetSpec, VehicleSpec

SCHEMA_ID = "https://mmframework.invalid/schemas/vehicle.schema.json"
DATASET_FILE_SCHEMA_ID = "https://mmframework.invalid/schemas/dataset-file.schema.json"
DATASET_FILE_SCHEMA = "dataset-file.schema.json"
"""File name of the dataset-file schema, written beside the spec's schema."""
_DRAFT = "https://json-schema.org/draft/2020-12/schema"


def schema_dict() -> dict[str, object]:
    """The schema as a dict; ``$schema`` allows a leading yaml-language-server comment in editors."""
    schema = VehicleSpec.model_json_schema()
    return {"$schema": _DRAFT, "$id": SCHEMA_ID, **schema}


def schema_text() -> str:
    """The schema as committed in ``schemas/vehicle.schema.json``."""
    return json.dumps(schema_dict(), indent=2, sort_keys=True) + "\n"


def dataset_file_schema_dict() -> dict[str, object]:
    """The schema of a file ``data.dataset`` names: any dataset keys, none required (files are merged)."""
    schema = DatasetSpec.model_json_schema()
    schema.pop("required", None)
    schema["title"] = "DatasetFile"
    schema["description"] = (
        "Keys of a vehicle spec's dataset section, written in a data file the spec names under data.dataset; "
        "the files and the spec's own dataset keys are merged, so no key is required here."
    )
    return {"$schema": _DRAFT, "$id": DATASET_FILE_SCHEMA_ID, **schema}


def dataset_file_schema_text() -> str:
    """The dataset-file schema as committed in ``schemas/dataset-file.schema.json``."""
    return json.dumps(dataset_file_schema_dict(), indent=2, sort_keys=True) + "\n"
