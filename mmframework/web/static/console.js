// The operator console: one WebSocket to the manager, everything drawn from its messages.
// Nothing received or typed is ever parsed as HTML: every text goes through textContent.
"use strict";

(function () {
  const $ = (id) => document.getElementById(id);
  const SIGNAL_NAMES = { oc: "OC", src: "SRC", cs: "CS" };
  // Plan-event fields that are not confidence signals (shown elsewhere, or not at all).
  const NOT_SIGNALS = new Set(["kind", "time", "prompt", "text", "tags", "unknown_tags", "prompt_kind", "command", "seconds", "decision"]);
  const state = { me: null, controller: null, threshold: null, socket: null, lastTask: null, seq: 0, pendingState: null };
  // Read by the browser tests and benchmarks/console_latency.py: wall-clock ms from a manager event to the page.
  // latencies: from the event's creation (ManagerEvent.time, before the session log's fsync); recorded: from the
  // hub's receiving it, after the session log has it.
  window.mmfConsole = { latencies: [], recorded: [], ready: false };

  function node(tag, cls, text) {
    const n = document.createElement(tag);
    if (cls) n.className = cls;
    if (text !== undefined && text !== null) n.textContent = String(text);
    return n;
  }

  function scrollChat() { const chat = $("chat"); chat.scrollTop = chat.scrollHeight; }

  function fmt(value) { return typeof value === "number" ? (Math.abs(value) >= 10 ? value.toFixed(0) : value.toFixed(2)) : String(value); }

  function tagChips(tags, unknown) {
    const box = node("div", "tags");
    for (const t of tags || []) box.appendChild(node("span", (unknown || []).includes(t) ? "tag unknown" : "tag", t));
    if (!box.childElementCount) box.appendChild(node("span", "tag", "(nothing)"));
    return box;
  }

  function decisionText(d) {
    if (d === undefined || d === null) return null;
    if (typeof d !== "object") return String(d);
    return Object.entries(d).map(([k, v]) => `${k}: ${typeof v === "object" ? JSON.stringify(v) : v}`).join("; ");
  }

  function planCard(e) {
    const card = node("div", "msg plan");
    card.dataset.kind = "plan";
    card.appendChild(node("div", null, `plan [${e.prompt_kind || "command"}]`));
    card.appendChild(tagChips(e.tags, e.unknown_tags));
    const signals = node("div", "signals");
    for (const [key, value] of Object.entries(e)) {
      if (NOT_SIGNALS.has(key) || typeof value !== "number") continue;
      const s = node("span", "signal");
      s.dataset.signal = key;
      s.appendChild(node("b", null, `${SIGNAL_NAMES[key] || key} `));
      s.appendChild(document.createTextNode(key in SIGNAL_NAMES ? value.toFixed(0) : fmt(value)));
      if (key === "cs" && state.threshold !== null && value < state.threshold) s.classList.add("low");
      signals.appendChild(s);
    }
    if (e.cs === null || e.cs === undefined) signals.appendChild(node("span", "signal", "not scored"));
    card.appendChild(signals);
    const said = decisionText(e.decision);
    let decision = said;
    if (decision === null) {
      // No decision in the event (an older manager): say what the event shows.
      if ((e.unknown_tags || []).length) decision = `undeclared tags: ${e.unknown_tags.join(", ")}`;
      else if (typeof e.cs === "number" && state.threshold !== null) decision = `CS ${e.cs >= state.threshold ? "≥" : "<"} threshold ${state.threshold}`;
    }
    if (decision !== null) {
      const d = node("div", "decision", said !== null ? `decision: ${decision}` : decision);
      d.dataset.decision = said !== null ? "event" : "derived";
      card.appendChild(d);
    }
    if (typeof e.seconds === "number") card.appendChild(node("div", "system", `planned in ${e.seconds.toFixed(2)} s`));
    return card;
  }

  function chatLine(e) {
    const d = e;
    switch (e.kind) {
      case "command": return node("div", "msg command", d.text);
      case "plan": return planCard(e);
      case "clarify": case "repeat": {
        const m = node("div", "msg question");
        m.appendChild(node("div", null, d.question));
        m.appendChild(node("div", "answer", `answer: ${d.answer === "" ? "(none)" : d.answer}`));
        return m;
      }
      case "rephrase": return node("div", "msg question", d.question);
      case "confirmed_plan_kept": return node("div", "msg system", `kept the plan you confirmed: ${(d.plan || []).join(", ")}`);
      case "skip": return node("div", "msg system", "skip: nothing to do for that request");
      case "stop": return node("div", "msg system", `stop: ${d.text}`);
      case "task_start": return node("div", "msg task", `> ${d.tag} ...`);
      case "task_result": {
        const bad = d.status !== "SUCCESS";
        return node("div", bad ? "msg task bad" : "msg task", `< ${d.tag}: ${d.status}${d.reason ? ` (${d.reason})` : ""}`);
      }
      case "failure": return node("div", "msg system", `'${d.task}' failed; re-planning with what happened`);
      case "replan": return node("div", "msg system", `re-planned after '${d.task}' failed: ${(d.plan || []).join(", ")}`);
      case "give_up": return node("div", "msg error", `'${d.task}' failed again; giving up after ${d.replans} re-plans`);
      case "resume": return node("div", "msg system", `resumed: ${(d.pending || []).length} queued task(s)`);
      default: {
        // A kind this page does not know yet: show its fields as text.
        const rest = Object.entries(d).filter(([k]) => k !== "kind" && k !== "time").map(([k, v]) => `${k}: ${typeof v === "object" ? JSON.stringify(v) : v}`);
        return node("div", "msg system", `${e.kind}${rest.length ? ` (${rest.join("; ")})` : ""}`);
      }
    }
  }

  function taskEvents(events) {
    const list = node("ul", "events");
    for (const ev of events || []) {
      if (ev.topic === "/rosout" || ev.level === "WARN" || ev.level === "ERROR") list.appendChild(node("li", null, ev.text));
    }
    return list;
  }

  function addEvent(e, live, sent) {
    const line = chatLine(e);
    if (line) { line.dataset.kind = e.kind; $("chat").appendChild(line); }
    if (e.kind === "task_start") {
      const li = node("li", "running");
      li.dataset.tag = e.tag;
      li.appendChild(node("span", null, `${e.tag}: running`));
      li.appendChild(node("ul", "events"));
      $("task-log").appendChild(li);
      state.lastTask = li;
    } else if (e.kind === "task_result") {
      const li = state.lastTask && state.lastTask.dataset.tag === e.tag ? state.lastTask : node("li");
      li.className = e.status === "SUCCESS" ? "" : "bad";
      li.replaceChildren(node("span", null, `${e.tag}: ${e.status}${e.reason ? ` (${e.reason})` : ""}`), taskEvents(e.events));
      li.dataset.status = e.status;
      if (!li.parentNode) $("task-log").appendChild(li);
      state.lastTask = null;
    }
    if (live && typeof e.time === "number") window.mmfConsole.latencies.push(Date.now() - e.time * 1000);
    if (live && typeof sent === "number") window.mmfConsole.recorded.push(Date.now() - sent * 1000);
  }

  function showProgress(msg) {
    const li = state.lastTask;
    if (!li) return;
    const list = li.querySelector("ul.events");
    for (const ev of msg.events || []) {
      if (ev.topic === "/rosout" || ev.level === "WARN" || ev.level === "ERROR") list.appendChild(node("li", null, ev.text));
    }
  }

  function list(values) { return values && values.length ? values.join(", ") : "-"; }

  function showState(s) {
    if (!s || !s.vehicle) return;
    $("vehicle").textContent = s.vehicle;
    state.threshold = s.threshold;
    $("running").textContent = s.running || (s.busy ? "(planning)" : "-");
    $("pending").textContent = list(s.pending);
    $("waiting").textContent = list(s.waiting);
    $("completed").textContent = list(s.completed);
    const body = $("memory").tBodies[0];
    body.replaceChildren();
    for (const [key, value] of Object.entries(s.memory || {})) {
      const row = node("tr");
      row.appendChild(node("td", null, key));
      row.appendChild(node("td", null, Array.isArray(value) ? (value.join(", ") || "(none)") : (typeof value === "object" && value !== null ? JSON.stringify(value) : String(value))));
      row.dataset.field = key;
      body.appendChild(row);
    }
    $("map-title").textContent = s.scene ? s.scene.title : "";
    window.mmfScene.render($("map"), $("legend"), s.scene);
  }

  // State comes several times a second while a task runs: draw only the newest, once per frame, so the
  // page keeps up with the events between them.
  function scheduleState(s) {
    const first = state.pendingState === null || state.pendingState === undefined;
    state.pendingState = s;
    if (first) {
      requestAnimationFrame(() => {
        const newest = state.pendingState;
        state.pendingState = null;
        if (newest) showState(newest);
      });
    }
  }

  function showQuestion(q) {
    const box = $("question");
    if (!q) { box.hidden = true; return; }
    box.hidden = false;
    $("question-text").textContent = q.text;
    $("question-plan").replaceChildren(...tagChips(q.plan).childNodes);
    const choices = $("choices");
    choices.replaceChildren();
    for (const choice of q.choices || []) {
      const b = node("button", "choice", choice);
      b.type = "button";
      b.dataset.answer = choice;
      b.addEventListener("click", () => send({ type: "answer", text: choice }));
      choices.appendChild(b);
    }
    controls();
  }

  function controls() {
    const mine = state.me !== null && state.controller === state.me;
    const status = $("control-status");
    status.textContent = mine ? "you have control" : state.controller === null ? "nobody has control" : "watching: another browser has control";
    status.className = `badge ${mine ? "ok" : "watch"}`;
    status.dataset.control = mine ? "mine" : "watching";
    $("take-control").hidden = mine;
    for (const id of ["command", "send", "stop", "abort", "answer-text"]) $(id).disabled = !mine;
    for (const b of document.querySelectorAll("#choices button, #answer-form button")) b.disabled = !mine;
  }

  function notice(text) { $("notice").textContent = text || ""; }

  function send(message) {
    if (!state.socket || state.socket.readyState !== WebSocket.OPEN) { notice("not connected"); return; }
    notice("");
    state.socket.send(JSON.stringify(message));
  }

  function onMessage(raw) {
    const msg = JSON.parse(raw.data);
    if (msg.seq) state.seq = msg.seq;
    switch (msg.type) {
      case "hello":
        state.me = msg.client;
        state.controller = msg.controller;
        $("chat").replaceChildren();
        $("task-log").replaceChildren();
        state.lastTask = null;
        state.pendingState = null;
        showState(msg.state);
        for (const e of msg.history) addEvent(e, false);
        showQuestion(msg.question);
        controls();
        scrollChat();
        window.mmfConsole.ready = true;
        document.body.dataset.ready = "1";
        break;
      case "event": addEvent(msg.event, true, msg.sent); scrollChat(); break;
      case "state": scheduleState(msg.state); break;
      case "progress": showProgress(msg); break;
      case "question": showQuestion(msg.question); break;
      case "control": state.controller = msg.controller; controls(); break;
      case "outcome": $("chat").appendChild(node("div", "msg system", `= ${msg.status}`)); scrollChat(); break;
      case "error": notice(msg.text); break;
      default: break;
    }
  }

  function connect() {
    const token = new URLSearchParams(location.search).get("token") || "";
    const url = `${location.protocol === "https:" ? "wss" : "ws"}://${location.host}/ws${token ? `?token=${encodeURIComponent(token)}` : ""}`;
    const socket = new WebSocket(url);
    state.socket = socket;
    socket.addEventListener("open", () => { $("conn").textContent = "connected"; $("conn").className = "badge ok"; });
    socket.addEventListener("message", onMessage);
    socket.addEventListener("close", (ev) => {
      $("conn").textContent = ev.code === 1008 ? "refused" : "disconnected";
      $("conn").className = "badge bad";
      state.me = null;
      controls();
      if (ev.code !== 1008) setTimeout(connect, 1000); // a slow browser cut off (1013) catches up on reconnect
    });
  }

  function init() {
    $("command-form").addEventListener("submit", (ev) => {
      ev.preventDefault();
      const text = $("command").value.trim();
      if (!text) return;
      send({ type: "command", text });
      $("command").value = "";
    });
    $("answer-form").addEventListener("submit", (ev) => {
      ev.preventDefault();
      send({ type: "answer", text: $("answer-text").value.trim() });
      $("answer-text").value = "";
    });
    $("stop").addEventListener("click", () => send({ type: "command", text: "stop" }));
    $("abort").addEventListener("click", () => send({ type: "command", text: "abort" }));
    $("take-control").addEventListener("click", () => send({ type: "take_control" }));
    if (!["127.0.0.1", "localhost", "[::1]"].includes(location.hostname)) {
      $("warning").hidden = false;
      $("warning").textContent = `This console is served on ${location.hostname}, not only on the vehicle's own machine: anyone with this URL controls the vehicle, and the connection is not encrypted.`;
    }
    controls();
    connect();
  }

  init();
})();
