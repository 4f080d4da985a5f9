"""Every hook is documented in docs/hooks.md, with each of its arguments and an example (datasette's meta-test)."""

from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HOOKS_MD = ROOT / "docs" / "hooks.md"


def hookspecs() -> dict[str, tuple[list[str], bool]]:
    """Hook name to (argument names, firstresult), parsed from mmframework/hookspecs.py."""
    tree = ast.parse((ROOT / "mmframework" / "hookspecs.py").read_text(encoding="utf-8"))
    found = {}
    for node in tree.body:
        if not isinstance(node, ast.FunctionDef):
            continue
        for deco in node.decorator_list:
            target = deco.func if isinstance(deco, ast.Call) else deco
            if isinstance(target, ast.Name) and target.id == "hookspec":
                first = isinstance(deco, ast.Call) and any(
                    k.arg == "firstresult" and isinstance(k.value, ast.Constant) and k.value.value is True
                    for k in deco.keywords
                )
                found[node.name] = ([a.arg for a in node.args.args], first)
    return found


def sections() -> dict[str, str]:
    """``## `name` `` heading to the text under it."""
    text = HOOKS_MD.read_text(encoding="utf-8")
    parts = re.split(r"^## `([a-z_]+)`\s*$", text, flags=re.MULTILINE)
    return dict(zip(parts[1::2], parts[2::2], strict=True))


def test_hookspecs_are_found() -> None:
    assert len(hookspecs()) >= 11 and "mmf_make_world" in hookspecs()


def test_no_section_documents_a_hook_that_does_not_exist() -> None:
    assert sorted(set(sections()) - set(hookspecs())) == []


@pytest.mark.parametrize("hook", sorted(hookspecs()))
def test_hook_is_documented_with_arguments_and_example(hook: str) -> None:
    body = sections().get(hook)
    assert body is not None, f"docs/hooks.md has no '## `{hook}`' section"
    args, first_result = hookspecs()[hook]
    for arg in args:
        assert re.search(rf"^- `{arg}`:", body, re.MULTILINE), f"{hook}: argument {arg!r} is not described"
    assert "```python" in body and "@mmframework.hookimpl" in body and f"def {hook}(" in body
    if first_result:
        assert "first non-None result wins" in " ".join(body.split())
    assert f"| `{hook}` |" in HOOKS_MD.read_text(encoding="utf-8"), f"{hook} is missing from the summary table"


@pytest.mark.parametrize("hook", sorted(hookspecs()))
def test_hook_examples_compile(hook: str) -> None:
    for block in re.findall(r"```python\n(.*?)```", sections()[hook], flags=re.DOTALL):
        compile(block, f"docs/hooks.md ({hook})", "exec")


def test_observe_manager_event_lists_every_event_kind() -> None:
    from mmframework.manager_events import EVENT_KINDS

    text = sections()["mmf_observe_manager_event"]
    listed = text.split("Kinds (`EVENT_KINDS`):", 1)[1].split("`event.to_dict()`", 1)[0]
    named = set(re.findall(r"`([a-z_]+)`", listed))
    assert named == set(EVENT_KINDS)
