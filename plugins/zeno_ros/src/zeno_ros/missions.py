"""The missions file: name tags to SIMM messages, and aliases that expand to sequences (thesis 6.4, 6.5).

The file is re-read at every dispatch, so an edited mission or a new tag takes effect without a restart.
An invalid edit is reported as one line and the last good configuration stays in force.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from importlib.resources import as_file, files
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

from pydantic import BaseModel, ConfigDict, Field, model_validator

from .errors import MissionsFileError, UnknownMissionError
from .simm import MissionType, SetInfoMissionManager
from .yamlfiles import load_yaml_model, read_text

if TYPE_CHECKING:
    from mmframework.spec.models import Operation

MISSIONS_ENV = "MMF_ZENO_MISSIONS"
"""Environment variable naming a missions file to use instead of the bundled one."""


class MissionsFileModel(BaseModel):
    """The missions YAML."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    missions: dict[str, SetInfoMissionManager] = Field(min_length=1, description="Name tag to SIMM message.")
    aliases: dict[str, list[str]] = Field(
        default_factory=dict, description="Name tag to the mission tags it expands to, in order."
    )

    @model_validator(mode="after")
    def _check_tags(self) -> MissionsFileModel:
        # SpecError (not ValueError) passes through pydantic with its field path, so the loader can add
        # the line of the offending entry.
        for section, tags in (("missions", list(self.missions)), ("aliases", list(self.aliases))):
            for tag in tags:
                if not tag.strip() or tag != " ".join(tag.split()):
                    raise MissionsFileError(
                        f"tag {tag!r} must be words separated by single spaces", field=f"{section}.{tag}"
                    )
        for name, targets in self.aliases.items():
            if name in self.missions:
                raise MissionsFileError(f"alias {name!r} is also a mission tag", field=f"aliases.{name}")
            if not targets:
                raise MissionsFileError(f"alias {name!r} expands to nothing", field=f"aliases.{name}")
            for i, target in enumerate(targets):
                if target not in self.missions:
                    known = ", ".join(self.missions)
                    raise MissionsFileError(f"unknown mission {target!r} (known: {known})", field=f"aliases.{name}.{i}")
        return self


@dataclass(frozen=True)
class MissionsConfig:
    """A loaded missions file.

    Attributes:
        missions: name tag to SIMM, in file order.
        aliases: alias tag to the mission tags it stands for.
        source: the file it was read from.
    """

    missions: Mapping[str, SetInfoMissionManager]
    aliases: Mapping[str, tuple[str, ...]]
    source: Path

    @property
    def tags(self) -> list[str]:
        """Every tag an operator may send: missions, then aliases, in file order."""
        return [*self.missions, *self.aliases]

    def resolve(self, tag: str) -> SetInfoMissionManager:
        """The SIMM message of a mission tag.

        Raises:
            UnknownMissionError: the tag is not a mission (aliases must be expanded first).
        """
        try:
            return self.missions[tag]
        except KeyError:
            if tag in self.aliases:
                msg = f"{tag!r} is an alias of {', '.join(self.aliases[tag])}; expand it first"
            else:
                msg = f"unknown mission {tag!r} in {self.source} (known: {', '.join(self.tags)})"
            raise UnknownMissionError(msg) from None

    def expand(self, tags: Iterable[str]) -> list[str]:
        """``tags`` with every alias replaced by its missions, e.g. 'make move A' by the per-colour moves.

        Raises:
            UnknownMissionError: a tag that is neither a mission nor an alias.
        """
        out: list[str] = []
        for tag in tags:
            if tag in self.aliases:
                out.extend(self.aliases[tag])
            else:
                self.resolve(tag)
                out.append(tag)
        return out

    def describe(self, tag: str) -> str:
        """The description of a tag (for an alias: what it expands to)."""
        if tag in self.aliases:
            return f"runs {', '.join(self.aliases[tag])}"
        return self.resolve(tag).description

    def is_stop(self, tag: str) -> bool:
        """Whether ``tag`` is a stop message (no tree: it aborts the running mission)."""
        return tag in self.missions and self.missions[tag].mission_tag is MissionType.STOP


def default_missions_path() -> Path:
    """``$MMF_ZENO_MISSIONS`` if set, else the bundled ``missions.yaml``."""
    override = os.environ.get(MISSIONS_ENV)
    if override:
        return Path(override)
    with as_file(files("zeno_ros") / "missions.yaml") as path:
        return Path(path)


def load_missions(path: Path, *, text: str | None = None) -> MissionsConfig:
    """Read and validate a missions file (``text``: its content, when already read).

    Raises:
        MissionsFileError: one line, ``file:line: field: message``.
    """
    model = load_yaml_model(path, MissionsFileModel, MissionsFileError, text=text)
    return MissionsConfig(
        missions=MappingProxyType(dict(model.missions)),
        aliases=MappingProxyType({k: tuple(v) for k, v in model.aliases.items()}),
        source=path,
    )


class MissionsFile:
    """A missions file re-read on every :meth:`reload`, keeping the last good configuration."""

    def __init__(self, path: Path | None = None) -> None:
        """Watch ``path`` (the default missions file when None); nothing is read until :meth:`reload`."""
        self.path = path if path is not None else default_missions_path()
        self._good: MissionsConfig | None = None
        self._text: str | None = None
        self.last_error: MissionsFileError | None = None

    def reload(self) -> MissionsConfig:
        """Re-read the file. On an invalid edit, record it in ``last_error`` and return the last good one.

        The text is compared with the last one read, so an unchanged file is not parsed again.

        Raises:
            MissionsFileError: the file is invalid and no earlier version was good.
        """
        try:
            text = read_text(self.path, MissionsFileError)
            if text != self._text or self._good is None:
                self._good = load_missions(self.path, text=text)
                self._text = text  # only once valid, so a bad edit is reported on every reload
            self.last_error = None
        except MissionsFileError as exc:
            self.last_error = exc
            if self._good is None:
                raise
        return self._good

    @property
    def current(self) -> MissionsConfig:
        """The configuration in force, loading it once if needed."""
        return self._good if self._good is not None else self.reload()


def missions_operations(config: MissionsConfig, known_subtrees: set[str]) -> list[Operation]:
    """The file's tags as spec operations: missions run their type's tree; stop and aliases have none.

    Raises:
        MissionsFileError: a mission type whose tree the spec does not declare.
    """
    operations: list[Operation] = []
    for tag, simm in config.missions.items():
        subtree = simm.mission_tag.subtree
        if subtree is not None and subtree not in known_subtrees:
            msg = f"mission_tag {int(simm.mission_tag)} needs subtree {subtree!r}, which the spec does not declare"
            raise MissionsFileError(msg, file=str(config.source), field=f"missions.{tag}.mission_tag")
        operations.append(_operation(tag, simm.description or tag, subtree))
    for tag, targets in config.aliases.items():
        operations.append(_operation(tag, f"runs {', '.join(targets)}", None))
    return operations


def _operation(tag: str, description: str, subtree: str | None) -> Operation:
    from mmframework.spec.models import Operation

    return Operation(tag=tag, description=description, subtree=subtree)
