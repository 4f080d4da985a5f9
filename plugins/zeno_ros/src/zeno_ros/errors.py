"""Errors of the zeno_ros plugin; all are ``MmfError``s, so the CLI prints them as one line."""

from __future__ import annotations

from mmframework.errors import MmfError, SpecError


class ZenoError(MmfError):
    """Base of the plugin's errors."""


class ScenarioError(SpecError):
    """A scenario YAML that does not load; reads like ``scenario.yaml:12: buoys.0.color: ...``."""


class MissionsFileError(SpecError):
    """A missions YAML that does not load; reads like ``missions.yaml:8: missions.go to NE goal.radius: ...``."""


class UnknownMissionError(ZenoError):
    """A name tag that the missions file does not define."""
