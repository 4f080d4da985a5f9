// The operator console: one WebSocket to the manager, everything drawn from its messages.
// Nothing received or typed is ever parsed as HTML: every text goes through textContent.
"use strict";

(function () {
  const $ = (id) => document.getElementById(id);
  const SIGNALS = [["oc", "OC"], ["src", "SRC"], ["cs", "CS"]];
  const state = { me: null, controller: null, threshold: null, socket: null, lastTask: null, seq: 0, pendingState: null, pendingScene: null, scene: null };
  // Read by the browser tests and benchmarks/console_latency.py: wall-clock ms from a manager event to the page.
  // latencies: from the event's creation (ManagerEvent.time, before the session log's fsync); recorded: from the
  // hub's receiving it, after the session log has it; odometry: from a live vehicle's odometry stamp to the map
  // drawn with it (`mmf serve --ros`).
  window.mmfConsole = { latencies: [], recorded: [], odometry: [], ready: false };

  function node(tag, cls, text) {
    const n = document.createElement(tag);
    if (cls) n.className = cls;
    if (text !== undefined && text !== null) n.textContent = String(text);
    return n;
  }

  function scrollChat() { const chat = $("chat"); chat.scrollTop = chat.scrollHeight; }

  // Every text of an event comes from the manager's words for it (mmframework/manager/event_words.py, sent
  // with the event): the page and the terminal chat say the same. An event without words (a log written
  // before they existed) shows its kind only, never a dump of its fields.
  function wordsOf(e) { return e.words || { title: String(e.kind || "event").replace(/_/g, " "), line: String(e.kind || "event").replace(/_/g, " "), details: [] }; }

  function tagChips(tags, unknown) {
    const box = node("div", "tags");
    for (const t of tags || []) box.appendChild(node("span", (unknown || []).includes(t) ? "tag unknown" : "tag", t));
    if (!box.childElementCount) box.appendChild(node("span", "tag", "(nothing)"));
    return box;
  }

  function details(lines, cls) {
    const list = node("ul", cls || "details");
    for (const line of lines || []) list.appendChild(node("li", null, line));
    return list;
  }

  function planCard(e, w) {
    const card = node("div", "msg plan");
    card.appendChild(node("div", "title", w.title));
    card.appendChild(tagChips(e.tags, e.unknown_tags));
    const signals = node("div", "signals");
    for (const [key, name] of SIGNALS) {
      if (typeof e[key] !== "number") continue;
      const s = node("span", "signal");
      s.dataset.signal = key;
      s.appendChild(node("b", null, `${name} `));
      s.appendChild(document.createTextNode(e[key].toFixed(0)));
      if (key === "cs" && state.threshold !== null && e[key] < state.threshold) s.classList.add("low");
      signals.appendChild(s);
    }
    if (e.cs === null || e.cs === undefined) signals.appendChild(node("span", "signal", "not scored"));
    card.appendChild(signals);
    let decision = w.decision ? `decision: ${w.decision}` : null;
    if (decision === null) {
      // No decision in the event (an older manager): say what the event shows.
      if ((e.unknown_tags || []).length) decision = `undeclared tags: ${e.unknown_tags.join(", ")}`;
      else if (typeof e.cs === "number" && state.threshold !== null) decision = `CS ${e.cs >= state.threshold ? "≥" : "<"} threshold ${state.threshold}`;
    }
    if (decision !== null) {
      const d = node("div", "decision", decision);
      d.dataset.decision = w.decision ? "event" : "derived";
      card.appendChild(d);
    }
    for (const line of w.details || []) card.appendChild(node("div", "system", line));
    return card;
  }

  function question(w, extra) {
    const m = node("div", "msg question");
    m.appendChild(node("div", null, w.question));
    if (w.answer !== undefined) m.appendChild(node("div", "answer", `answer: ${w.answer}`));
    if (extra) m.appendChild(node("div", "outcome", extra));
    return m;
  }

  function said(cls, w) {
    const m = node("div", cls, w.line);
    if ((w.details || []).length) m.appendChild(details(w.details));
    return m;
  }

  function chatLine(e) {
    const w = wordsOf(e);
    switch (e.kind) {
      case "command": return node("div", "msg command", e.text);
      case "plan": return planCard(e, w);
      case "clarify": case "repeat": case "rephrase": return question(w);
      case "confirm": case "unknown_outcome": return question(w, w.line);
      case "task_start": return said("msg task", w);
      case "task_result": return said(e.status !== "SUCCESS" ? "msg task bad" : "msg task", w);
      case "give_up": case "link_lost": case "error": return said("msg error", w);
      default: return said("msg system", w);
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
    // The values in words, as the manager says them (event_words.plain): lists joined, no raw structures.
    const words = s.memory_words || {};
    for (const key of Object.keys(s.memory || {})) {
      const row = node("tr");
      row.appendChild(node("td", null, key));
      row.appendChild(node("td", null, key in words ? words[key] : "-"));
      row.dataset.field = key;
      body.appendChild(row);
    }
    showLink(s.link);
    drawScene(s.scene);
  }

  function drawScene(scene) {
    state.scene = scene || null;
    $("map-title").textContent = scene ? scene.title : "";
    window.mmfScene.render($("map"), $("legend"), scene);
  }

  // A live vehicle's link (`mmf serve --ros`): up, lost or not heard yet; absent in-process.
  function showLink(link) {
    const badge = $("link");
    if (!link) { badge.hidden = true; return; }
    badge.hidden = false;
    badge.textContent = link.text;
    badge.className = `badge ${link.status === "up" ? "ok" : "bad"}`;
    badge.dataset.link = link.status;
  }

  // A live vehicle (`mmf serve --ros`, web/live.py) sends its whole map when it changed ("scene") and its pose
  // as it moves ("pose": the vehicle's marker, always the map's last shape). Drawn once per frame, newest only.
  function scheduleScene(scene, link, stamp) {
    const first = state.pendingScene === null;
    state.pendingScene = { scene, link: link || (state.pendingScene && state.pendingScene.link), stamp };
    if (first) {
      requestAnimationFrame(() => {
        const newest = state.pendingScene;
        state.pendingScene = null;
        if (!newest) return; // a reconnect's hello drew everything since
        drawScene(newest.scene);
        if (newest.link) showLink(newest.link);
        if (typeof newest.stamp === "number") window.mmfConsole.odometry.push(Date.now() - newest.stamp * 1000);
      });
    }
  }

  function movedVehicle(msg) {
    const base = state.pendingScene ? state.pendingScene.scene : state.scene;
    if (!base) return;
    const shapes = base.shapes.slice();
    const last = shapes[shapes.length - 1];
    if (last && last.kind === "marker" && last.legend === msg.vehicle.legend) shapes[shapes.length - 1] = msg.vehicle;
    else shapes.push(msg.vehicle);
    scheduleScene({ ...base, shapes }, null, msg.stamp);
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
        state.pendingScene = null;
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
      case "scene": scheduleScene(msg.scene, msg.link, null); break; // not timed: its pose may be old
      case "pose": movedVehicle(msg); break;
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
