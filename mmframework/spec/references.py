"""Cross-reference checks of a loaded spec, with messages naming both ends."""

from __future__ import annotations

from typing import TYPE_CHECKING

from mmframework.errors import SpecError

from .values import check_memory_value

if TYPE_CHECKING:
    from .models import TreeNode, VehicleSpec


def _known(names: list[str]) -> str:
    return ", ".join(names) if names else "none declared"


def check_references(spec: VehicleSpec) -> None:
    """Raise SpecError (with a dotted field path) for the first dangling or duplicate reference."""
    _check_unique(spec)
    trees = sorted(spec.behavior_trees)
    for i, op in enumerate(spec.operations):
        if op.subtree is not None and op.subtree not in spec.behavior_trees:
            raise SpecError(
                f"unknown subtree {op.subtree!r} (known: {_known(trees)})",
                field=f"operations.{i}.subtree",
                hint="add it under behavior_trees",
            )
    for name, node in spec.behavior_trees.items():
        _check_tree(spec, node, f"behavior_trees.{name}", trail=[name])
    fields = [f.name for f in spec.memory]
    for name in spec.keyword_filters.fields:
        if name not in fields:
            raise SpecError(
                f"unknown memory field {name!r} (known: {_known(fields)})", field=f"keyword_filters.fields.{name}"
            )
    for name, words in spec.keyword_filters.fields.items():
        if not words:
            raise SpecError(
                "empty keyword list",
                field=f"keyword_filters.fields.{name}",
                hint="remove the entry to always include the field",
            )
    if spec.manager.completed_field is not None and spec.manager.completed_field not in fields:
        raise SpecError(
            f"unknown memory field {spec.manager.completed_field!r} (known: {_known(fields)})",
            field="manager.completed_field",
        )
    _check_dataset(spec, fields)
    _check_dev_sets(spec)
    _check_phrasings(spec)
    from .bounds import check_bounds

    check_bounds(spec)


def _check_unique(spec: VehicleSpec) -> None:
    seen: dict[str, int] = {}
    for i, op in enumerate(spec.operations):
        if op.tag in seen:
            raise SpecError(f"duplicate tag {op.tag!r} (also operations.{seen[op.tag]})", field=f"operations.{i}.tag")
        seen[op.tag] = i
    names: dict[str, int] = {}
    for i, mf in enumerate(spec.memory):
        if mf.name in names:
            raise SpecError(
                f"duplicate memory field {mf.name!r} (also memory.{names[mf.name]})", field=f"memory.{i}.name"
            )
        names[mf.name] = i
    ids: dict[str, int] = {}
    for i, plan in enumerate(spec.dataset.plans):
        if plan.id in ids:
            raise SpecError(
                f"duplicate plan id {plan.id!r} (also dataset.plans.{ids[plan.id]})", field=f"dataset.plans.{i}.id"
            )
        ids[plan.id] = i


def _check_tree(spec: VehicleSpec, node: TreeNode, path: str, trail: list[str]) -> None:
    from .models import CompositeNode, DecoratorNode, SubtreeRef

    if isinstance(node, SubtreeRef):
        if node.subtree not in spec.behavior_trees:
            raise SpecError(
                f"unknown subtree {node.subtree!r} (known: {_known(sorted(spec.behavior_trees))})",
                field=f"{path}.subtree",
            )
        if node.subtree in trail:
            raise SpecError(f"subtree cycle {' -> '.join([*trail, node.subtree])}", field=f"{path}.subtree")
        _check_tree(spec, spec.behavior_trees[node.subtree], path, [*trail, node.subtree])
    elif isinstance(node, CompositeNode):
        for i, child in enumerate(node.children):
            _check_tree(spec, child, f"{path}.children.{i}", trail)
    elif isinstance(node, DecoratorNode):
        _check_tree(spec, node.child, f"{path}.child", trail)


def _check_tags(tags: list[str], known: list[str], path: str) -> None:
    for j, tag in enumerate(tags):
        if tag not in known:
            raise SpecError(f"unknown tag {tag!r} (known: {_known(known)})", field=f"{path}.{j}")


def _check_dataset(spec: VehicleSpec, fields: list[str]) -> None:
    known_tags = spec.tags if spec.operations_source is None else []
    for name, variations in spec.dataset.requests.items():
        for part in ("train", "test"):
            for j, text in enumerate(getattr(variations, part)):
                if not text.strip():
                    raise SpecError("empty command variation", field=f"dataset.requests.{name}.{part}.{j}")
    _check_mirrors(spec)
    for i, plan in enumerate(spec.dataset.plans):
        path = f"dataset.plans.{i}"
        if plan.request not in spec.dataset.requests:
            raise SpecError(
                f"unknown request {plan.request!r} (known: {_known(sorted(spec.dataset.requests))})",
                field=f"{path}.request",
            )
        if known_tags:
            _check_tags(plan.plan, known_tags, f"{path}.plan")
            for k, corr in enumerate(plan.corrections):
                _check_tags(corr.previous, known_tags, f"{path}.corrections.{k}.previous")
            if plan.failure is not None:
                _check_tags([plan.failure.task], known_tags, f"{path}.failure.task")
                _check_tags(plan.failure.remaining, known_tags, f"{path}.failure.remaining")
            _check_tags(plan.repeat_previous, known_tags, f"{path}.repeat_previous")
        if plan.prompt_type == "failure" and plan.failure is None:
            raise SpecError("failure batch without a failure case", field=f"{path}.failure")
        if plan.prompt_type == "repeat" and not (plan.repeat and plan.repeat_previous):
            raise SpecError("repeat batch needs repeat answers and repeat_previous", field=f"{path}.repeat")
        for k, state in enumerate(plan.memory):
            for name, value in state.items():
                if name not in fields:
                    raise SpecError(
                        f"unknown memory field {name!r} (known: {_known(fields)})", field=f"{path}.memory.{k}.{name}"
                    )
                field = spec.memory_field(name)
                options = value if isinstance(value, list) and field.type != "list" else [value]
                for option in options:
                    try:
                        check_memory_value(field, option)
                    except ValueError as exc:
                        raise SpecError(str(exc), field=f"{path}.memory.{k}.{name}") from None


def _check_dev_sets(spec: VehicleSpec) -> None:
    groups = list(spec.dataset.requests)
    if spec.confidence.novelty_limit == "fitted" and not spec.data.dev_sets:
        raise SpecError(
            "a fitted novelty limit needs development sets to fit on",
            field="confidence.novelty_limit",
            hint="name them under data.dev_sets, or give the limit as a number",
        )
    for name in spec.data.exam_sets:
        if name in spec.data.dev_sets:
            raise SpecError(
                f"exam set {name!r} has the name of a development set: give it another", field=f"data.exam_sets.{name}"
            )
    for section, name, held_out in spec.data.held_out_sets():
        if held_out.request is not None and held_out.request not in spec.dataset.requests:
            raise SpecError(
                f"unknown request group {held_out.request!r} (known: {_known(groups)})",
                field=f"data.{section}.{name}.request",
            )


def _check_phrasings(spec: VehicleSpec) -> None:
    from .keywords import keyword_in

    groups = list(spec.dataset.requests)
    for name in spec.dataset.phrasings:
        if name not in spec.dataset.requests:
            raise SpecError(
                f"unknown request group {name!r} (known: {_known(groups)})", field=f"dataset.phrasings.{name}"
            )
    recipe = spec.data.phrasings
    if recipe is not None and recipe.out_of_domain not in spec.dataset.requests:
        raise SpecError(
            f"unknown request group {recipe.out_of_domain!r} (known: {_known(groups)})",
            field="data.phrasings.out_of_domain",
        )
    kept = recipe.requests if recipe is not None and recipe.requests is not None else []
    for i, name in enumerate(kept):
        if name not in spec.dataset.requests:
            raise SpecError(
                f"unknown request group {name!r} (known: {_known(groups)})", field=f"data.phrasings.requests.{i}"
            )
    noise = spec.dataset.augmentation
    if noise is None or not spec.keyword_filters.enabled:
        return
    keywords = {k for words in spec.keyword_filters.fields.values() for k in words}
    for i, filler in enumerate(noise.fillers):
        hit = sorted(k for k in keywords if keyword_in(filler, k))
        if hit:
            raise SpecError(
                f"filler {filler!r} holds the keyword {hit[0]!r}: it would change the memory the prompt shows",
                field=f"dataset.augmentation.fillers.{i}",
            )


def _check_mirrors(spec: VehicleSpec) -> None:
    known = sorted(spec.dataset.requests)
    for i, mirror in enumerate(spec.dataset.mirrors):
        path = f"dataset.mirrors.{i}"
        for source, image in mirror.requests.items():
            # A bad key is reported on the mapping, a bad value on its key.
            for name, field in ((source, f"{path}.requests"), (image, f"{path}.requests.{source}")):
                if name not in spec.dataset.requests:
                    raise SpecError(f"unknown request {name!r} (known: {_known(known)})", field=field)
        for word, image in mirror.words.items():
            if not word.strip() or not image.strip() or word.lower() == image.lower():
                raise SpecError("a mirrored word needs a different, non-empty image", field=f"{path}.words.{word}")
