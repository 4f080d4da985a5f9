"""The experiment report: thesis 7.3's success rates, confidence tables 3-5, resources (table 6), latency
(table 7) and the operators' effort (7.3.2), as Markdown, JSON and one PNG of plots."""

from __future__ import annotations

import json
import statistics
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .runner import SessionResult
from .sessions import SET_TITLES, SETS

REPORT_STEM = "zeno_ros-experiment"
MANAGERS = ("slm", "rule_based")
MANAGER_TITLES = {"slm": "SLM manager", "rule_based": "Rule-based"}


def describe(values: Sequence[float]) -> dict[str, float | int | None]:
    """Mean, standard deviation (sample), minimum and maximum; None fields for no values."""
    if not values:
        return {"n": 0, "mean": None, "std": None, "min": None, "max": None}
    std = statistics.stdev(values) if len(values) > 1 else 0.0
    return {
        "n": len(values),
        "mean": round(statistics.fmean(values), 3),
        "std": round(std, 3),
        "min": round(min(values), 3),
        "max": round(max(values), 3),
    }


def success_rate(results: Iterable[SessionResult], manager: str) -> dict[str, Any]:
    """Served feasible tasks out of all feasible tasks sent, for one manager."""
    steps = [s for r in results if r.manager == manager for s in r.steps if s.feasible]
    served = sum(s.success for s in steps)
    return {"served": served, "tasks": len(steps), "rate": round(served / len(steps), 4) if steps else None}


def confidence_by_mission(results: Iterable[SessionResult]) -> dict[str, dict[str, float | int | None]]:
    """Confidence score of every planner response, by the mission it named, plus ``Overall``."""
    by_plan: dict[str, list[float]] = {}
    for r in results:
        for step in r.steps:
            for p in step.plans:
                if p.cs is not None:
                    by_plan.setdefault(p.plan, []).append(p.cs)
    table = {"Overall": describe([v for vs in by_plan.values() for v in vs])}
    for plan in sorted(by_plan, key=lambda k: -statistics.fmean(by_plan[k])):
        table[plan] = describe(by_plan[plan])
    return table


@dataclass(frozen=True)
class ExperimentInputs:
    """What the report is built from besides the sessions."""

    model: dict[str, Any]
    accuracy: dict[str, Any] | None
    seconds: float
    quick: bool
    per_set: int


def build_report(results: Sequence[SessionResult], inputs: ExperimentInputs) -> dict[str, Any]:
    """Every figure of the report, JSON-ready."""
    slm = [r for r in results if r.manager == "slm"]
    sets: dict[str, Any] = {}
    for i, name in enumerate(SETS):
        in_set = [r for r in results if r.set_name == name]
        upto = [r for r in results if r.set_name in SETS[: i + 1]]
        sets[name] = {
            "title": SET_TITLES[name],
            "sessions": len({r.session for r in in_set}),
            "success": {m: success_rate(in_set, m) for m in MANAGERS},
            "success_cumulative": {m: success_rate(upto, m) for m in MANAGERS},
            "confidence_cumulative": confidence_by_mission(r for r in upto if r.manager == "slm"),
        }
    failures = [
        {"session": r.session, "manager": r.manager, **s.to_dict()}
        for r in results
        for s in r.steps
        if s.feasible and not s.success
    ]
    resources = {
        m: {
            "cpu_mean": describe([r.usage.cpu_mean for r in results if r.manager == m]),
            "cpu_peak": describe([r.usage.cpu_peak for r in results if r.manager == m]),
            "rss_mean": describe([r.usage.rss_mean for r in results if r.manager == m]),
            "rss_peak": describe([r.usage.rss_peak for r in results if r.manager == m]),
        }
        for m in MANAGERS
    }
    effort = {
        m: {
            "commands_per_session": describe([r.commands_sent for r in results if r.manager == m]),
            "missions_per_session": describe([r.missions_run for r in results if r.manager == m]),
        }
        for m in MANAGERS
    }
    overall = {m: success_rate(results, m) for m in MANAGERS}
    peak_rss = max((r.usage.rss_peak for r in slm), default=0.0)
    slm_rate, rb_rate = overall["slm"]["rate"], overall["rule_based"]["rate"]
    return {
        "vehicle": "zeno_ros",
        "quick": inputs.quick,
        "sessions_per_set": inputs.per_set,
        "seconds": round(inputs.seconds, 1),
        "model": inputs.model,
        "test_accuracy": inputs.accuracy,
        "success_overall": overall,
        "sets": sets,
        "failures": failures,
        "resources": resources,
        "latency_ms": describe([x for r in slm for x in r.latencies_ms]),
        "effort": effort,
        "targets": {
            "test_sequence_accuracy>=0.98": None
            if inputs.accuracy is None
            else inputs.accuracy["sequence_accuracy"] >= 0.98,
            "slm_success>=0.938": None if slm_rate is None else slm_rate >= 0.938,
            "slm_success>=rule_based": None if slm_rate is None or rb_rate is None else slm_rate >= rb_rate,
            "slm_peak_rss<800MB": peak_rss < 800.0,
        },
        "sessions": [r.to_dict() for r in results],
    }


def _pct(x: float | None) -> str:
    return "-" if x is None else f"{100 * x:.1f}%"


def _num(x: Any, digits: int = 2) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def _rate(s: dict[str, Any]) -> str:
    return f"{_pct(s['rate'])} ({s['served']}/{s['tasks']})"


def _stats_row(label: str, d: dict[str, Any], digits: int = 2) -> str:
    cells = " | ".join(_num(d[k], digits) for k in ("mean", "std", "min", "max"))
    return f"| {label} | {cells} |"


def render_markdown(report: dict[str, Any]) -> str:
    """The report for people."""
    lines = ["# Zeno experiments: SLM mission manager vs rule-based manager (thesis 6.6.1, 7.3)", ""]
    model = report["model"]
    refit = model.get("refit")
    kept = f", refit on training + validation, {refit['kept_epoch']} epochs" if refit else ""
    lines += [
        f"Model: `{model.get('folder')}` ({model.get('backend')}, overrides {model.get('overrides') or 'none'}"
        f"{kept}). "
        f"{report['sessions_per_set']} session(s) per set; experiment time {report['seconds']:.0f} s"
        f"{' (quick run)' if report['quick'] else ''}.",
        "",
        "Every session runs twice on a fresh simulator with the same seed: through the SLM mission manager "
        "(the trained planner, confidence, clarification and repeat dialogue, automatic re-planning with the "
        "failure context) and as a rule-based operator who sends missions.yaml tags with the `mmf send` code "
        "path and sends plan B after seeing plan A fail. A task counts as served when the right missions were "
        "chosen and succeeded (plan A failing and plan B succeeding is a success, as in the thesis). The "
        "pipeline survey, which Zeno cannot do, is left out of the success rate.",
        "",
    ]
    acc = report["test_accuracy"]
    if acc is not None:
        lines += [
            "## Planner test set",
            "",
            f"Sequence accuracy {acc['sequence_accuracy']:.4f} ({acc['correct']}/{acc['examples']} examples, "
            f"{acc['source']}); invented tags: {acc['invented_tags']}.",
            "",
        ]
    lines += [
        "## Success rates",
        "",
        "| set | sessions | SLM manager | Rule-based | SLM (cumulative) | Rule-based (cumulative) |",
    ]
    lines.append("|---|---|---|---|---|---|")
    for s in report["sets"].values():
        lines.append(
            f"| {s['title']} | {s['sessions']} | {_rate(s['success']['slm'])} | {_rate(s['success']['rule_based'])} "
            f"| {_rate(s['success_cumulative']['slm'])} | {_rate(s['success_cumulative']['rule_based'])} |"
        )
    o = report["success_overall"]
    lines += ["", f"All three sets: SLM manager {_rate(o['slm'])}, rule-based {_rate(o['rule_based'])}.", ""]
    lines += ["### Failures", ""]
    if not report["failures"]:
        lines += ["None.", ""]
    for f in report["failures"]:
        who = "SLM manager only" if f["blame"] == "slm" else "both systems (execution)"
        lines.append(
            f"- {f['session']} ({MANAGER_TITLES[f['manager']]}), task {f['task']}: command {f['command']!r} "
            f"-> plan {', '.join(f['plan']) or '(none)'} (expected {', '.join(f['expected'])}), status "
            f"{f['status']}, missions {', '.join(f['missions']) or 'none'}. Error of: {who}."
        )
    lines.append("")
    for i, s in enumerate(report["sets"].values()):
        sessions = sum(report["sets"][n]["sessions"] for n in list(report["sets"])[: i + 1])
        table = s["confidence_cumulative"]
        samples = table["Overall"]["n"]
        which = "set 1" if i == 0 else f"sets 1-{i + 1}"
        lines += [
            f"## Confidence score by mission type: {which} ({sessions} sessions, {samples} samples)",
            "",
            "| mission type | mean (%) | std (%) | min (%) | max (%) |",
            "|---|---|---|---|---|",
        ]
        lines += [_stats_row(k if k != "Overall" else "**Overall**", v) for k, v in table.items()]
        lines.append("")
    res = report["resources"]
    lines += [
        f"## Resources per session ({sum(s['sessions'] for s in report['sets'].values())} sessions)",
        "",
        "Process CPU (percent of one core) and resident memory of the manager process, sampled every 0.2 s; "
        "the planner and the simulator run in the same process.",
        "",
    ]
    for m in MANAGERS:
        lines += [
            f"**{MANAGER_TITLES[m]}**",
            "",
            "| metric | mean | std | min | max |",
            "|---|---|---|---|---|",
            _stats_row("Average CPU usage (%)", res[m]["cpu_mean"]),
            _stats_row("Peak CPU usage (%)", res[m]["cpu_peak"]),
            _stats_row("Average memory (MB)", res[m]["rss_mean"]),
            _stats_row("Peak memory (MB)", res[m]["rss_peak"]),
            "",
        ]
    lat = report["latency_ms"]
    lines += [
        f"## Dispatch latency ({lat['n']} missions)",
        "",
        "From the manager's decision (the accepted plan, the repeat answer, the re-plan, or the end of the "
        "previous queued mission) to the mission reaching the vehicle (`ZenoWorld.begin_mission`, the SIMM "
        "message): the manager's checks, alias expansion, state save, session log and tree build.",
        "",
        "| metric | mean (ms) | std (ms) | min (ms) | max (ms) |",
        "|---|---|---|---|---|",
        _stats_row("Plan to dispatch", lat, 3),
        "",
        "## Operator effort (thesis 7.3.2)",
        "",
        "Messages the scripted operator sent (SLM: commands plus answers to questions; rule-based: `mmf send` "
        "calls) and missions the vehicle performed, per session. The rule-based operator surveys every "
        "quadrant for the pipeline, as the thesis's operators did; the SLM manager answers skip.",
        "",
        "| manager | commands per session (mean) | min | max | missions per session (mean) | min | max |",
        "|---|---|---|---|---|---|---|",
    ]
    for m in MANAGERS:
        c, n = report["effort"][m]["commands_per_session"], report["effort"][m]["missions_per_session"]
        lines.append(
            f"| {MANAGER_TITLES[m]} | {_num(c['mean'], 1)} | {c['min']} | {c['max']} | {_num(n['mean'], 1)} "
            f"| {n['min']} | {n['max']} |"
        )
    lines += ["", "## Targets", ""]
    for name, ok in report["targets"].items():
        lines.append(f"- {name}: {'-' if ok is None else 'met' if ok else 'NOT met'}")
    lines += ["", "## Sessions", ""]
    for r in report["sessions"]:
        if r["manager"] != "slm":
            continue
        lines.append(f"### {r['session']}")
        lines.append("")
        lines.append("| task | command | plan | CS | status | missions | questions |")
        lines.append("|---|---|---|---|---|---|---|")
        for s in r["steps"]:
            cs = next((p["cs"] for p in reversed(s["plans"]) if p["kind"] != "failure"), None)
            asked = "; ".join(f"{q['kind']}: {q['answer']}" for q in s["questions"]) or "-"
            lines.append(
                f"| {s['task']} | {s['command']} | {', '.join(s['plan'])} | {_num(cs, 1)} | {s['status']} "
                f"| {', '.join(s['missions']) or '-'} | {asked} |"
            )
        lines.append("")
    return "\n".join(lines).rstrip() + "\n"


def plot_report(report: dict[str, Any], path: Path) -> Path:
    """Success rates, confidence by mission type, memory per session and the latency histogram."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 2, figsize=(13, 9))
    ax = axes[0][0]
    names = list(report["sets"])
    width = 0.38
    for k, m in enumerate(MANAGERS):
        rates = [100 * (report["sets"][n]["success"][m]["rate"] or 0.0) for n in names]
        ax.bar([i + (k - 0.5) * width for i in range(len(names))], rates, width, label=MANAGER_TITLES[m])
    ax.set_xticks(range(len(names)), [n.replace("_", "\n") for n in names])
    ax.set_ylim(0, 105)
    ax.set_ylabel("success rate (%)")
    ax.set_title("Success rate per set")
    ax.legend(loc="lower right")

    ax = axes[0][1]
    by_plan: dict[str, list[float]] = {}
    for r in report["sessions"]:
        if r["manager"] == "slm":
            for s in r["steps"]:
                for p in s["plans"]:
                    if p["cs"] is not None:
                        by_plan.setdefault(p["plan"], []).append(p["cs"])
    if by_plan:
        labels = sorted(by_plan)
        ax.boxplot([by_plan[k] for k in labels], orientation="horizontal")
        ax.set_yticks(range(1, len(labels) + 1), labels)
    ax.axvline(50.0, color="grey", linestyle="--", linewidth=1)
    ax.set_xlabel("confidence score (%)")
    ax.set_title("Confidence by mission type (all sets)")

    ax = axes[1][0]
    for m in MANAGERS:
        sessions = [r for r in report["sessions"] if r["manager"] == m]
        ax.plot(
            range(1, len(sessions) + 1),
            [r["usage"]["rss_peak"] for r in sessions],
            "o-",
            label=f"{MANAGER_TITLES[m]} peak",
        )
        ax.plot(
            range(1, len(sessions) + 1),
            [r["usage"]["rss_mean"] for r in sessions],
            "x--",
            label=f"{MANAGER_TITLES[m]} mean",
        )
    ax.set_xlabel("session")
    ax.set_ylabel("RSS (MB)")
    ax.set_title("Manager process memory per session")
    ax.legend(fontsize=8)

    ax = axes[1][1]
    latencies = [x for r in report["sessions"] if r["manager"] == "slm" for x in r["latencies_ms"]]
    ax.hist(latencies or [0.0], bins=30)
    ax.set_xlabel("plan to dispatch (ms)")
    ax.set_ylabel("missions")
    ax.set_title("Dispatch latency (SLM manager)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def write_report(report: dict[str, Any], out: Path) -> tuple[Path, Path, Path]:
    """``zeno_ros-experiment.md``, ``.json`` and ``.png`` in ``out``."""
    from mmframework.fileio import write_text_atomic

    out.mkdir(parents=True, exist_ok=True)
    md = out / f"{REPORT_STEM}.md"
    js = out / f"{REPORT_STEM}.json"
    png = out / f"{REPORT_STEM}.png"
    write_text_atomic(js, json.dumps(report, indent=1, sort_keys=True) + "\n")
    write_text_atomic(md, render_markdown(report))
    plot_report(report, png)
    return md, js, png
