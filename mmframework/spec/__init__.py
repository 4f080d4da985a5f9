"""The vehicle spec: pydantic models, YAML loading with line numbers, and the JSON schema."""

from __future__ import annotations

from .loader import load_spec
from .models import VehicleSpec

__all__ = ["VehicleSpec", "load_spec"]
