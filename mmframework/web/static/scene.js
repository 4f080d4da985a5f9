// Draws a scene (mmframework.scene, as JSON) into an SVG. No vehicle-specific code: shapes only.
// x runs right and y up in the scene; SVG's y runs down, so every y is flipped against the top bound.
"use strict";

(function () {
  const NS = "http://www.w3.org/2000/svg";

  function el(name, attrs) {
    const node = document.createElementNS(NS, name);
    for (const [key, value] of Object.entries(attrs || {})) node.setAttribute(key, String(value));
    return node;
  }

  function extent(scene) {
    if (scene.bounds) return scene.bounds;
    const xs = [], ys = [];
    for (const s of scene.shapes) {
      if (s.points) for (const p of s.points) { xs.push(p[0]); ys.push(p[1]); }
      else if (s.kind === "circle") { xs.push(s.center[0] - s.radius, s.center[0] + s.radius); ys.push(s.center[1] - s.radius, s.center[1] + s.radius); }
      else if (s.at) { xs.push(s.at[0]); ys.push(s.at[1]); }
    }
    if (!xs.length) return [0, 0, 1, 1];
    const pad = 0.05 * Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys), 1);
    return [Math.min(...xs) - pad, Math.min(...ys) - pad, Math.max(...xs) + pad, Math.max(...ys) + pad];
  }

  function stroke(s) {
    const attrs = { stroke: s.colour, "stroke-width": s.width, "vector-effect": "non-scaling-stroke" };
    if (s.dashed) attrs["stroke-dasharray"] = "6 4";
    return attrs;
  }

  function markerPath(symbol, size) {
    const r = size / 2;
    if (symbol === "diamond") return `M0 ${-r} L${r} 0 L0 ${r} L${-r} 0 Z`;
    if (symbol === "square") return `M${-r} ${-r} H${r} V${r} H${-r} Z`;
    if (symbol === "arrow") return `M${r * 1.3} 0 L${-r} ${r * 0.8} L${-r * 0.5} 0 L${-r} ${-r * 0.8} Z`;
    return null;
  }

  function render(container, legendList, scene) {
    container.replaceChildren();
    if (legendList) legendList.replaceChildren();
    if (!scene) {
      const p = document.createElement("p");
      p.textContent = "This vehicle's plugin draws no map.";
      container.appendChild(p);
      return;
    }
    const [x0, y0, x1, y1] = extent(scene);
    const width = x1 - x0, height = y1 - y0;
    const px = Math.max(container.clientWidth || 600, 200);
    const unit = Math.max(width, height) / px; // scene units per screen pixel
    const svg = el("svg", { viewBox: `${x0} 0 ${width} ${height}`, preserveAspectRatio: "xMidYMid meet", role: "img" });
    svg.dataset.shapes = String(scene.shapes.length);
    const Y = (y) => y1 - y;
    svg.appendChild(el("rect", { x: x0, y: 0, width, height, fill: scene.background }));
    if (scene.grid) {
      const grid = el("g", { stroke: "#3d5b73", "stroke-width": 0.5, "vector-effect": "non-scaling-stroke" });
      for (let x = Math.ceil(x0 / scene.grid) * scene.grid; x <= x1; x += scene.grid) grid.appendChild(el("line", { x1: x, x2: x, y1: 0, y2: height, "vector-effect": "non-scaling-stroke" }));
      for (let y = Math.ceil(y0 / scene.grid) * scene.grid; y <= y1; y += scene.grid) grid.appendChild(el("line", { x1: x0, x2: x1, y1: Y(y), y2: Y(y), "vector-effect": "non-scaling-stroke" }));
      svg.appendChild(grid);
    }
    const shapes = scene.shapes.map((s, i) => [s, i]).sort((a, b) => (a[0].layer - b[0].layer) || (a[1] - b[1]));
    const legends = new Map();
    for (const [s] of shapes) {
      let node;
      if (s.kind === "polygon" || s.kind === "line") {
        const points = s.points.map((p) => `${p[0]},${Y(p[1])}`).join(" ");
        node = el(s.kind === "polygon" ? "polygon" : "polyline", { points, fill: s.kind === "polygon" && s.fill ? s.fill : "none", ...stroke(s) });
      } else if (s.kind === "circle") {
        node = el("circle", { cx: s.center[0], cy: Y(s.center[1]), r: s.radius, fill: s.fill || "none", ...stroke(s) });
      } else if (s.kind === "marker") {
        const size = s.size * unit * 1.6;
        const path = markerPath(s.symbol, size);
        // Scene headings turn counter-clockwise from x; SVG rotations turn clockwise (its y is flipped).
        const turn = s.symbol === "arrow" ? -(s.heading ?? 90) : 0;
        const transform = `translate(${s.at[0]} ${Y(s.at[1])}) rotate(${turn})`;
        const attrs = { fill: s.fill, ...stroke(s), transform };
        node = path ? el("path", { d: path, ...attrs }) : el("circle", { r: size / 2, ...attrs });
        node.dataset.symbol = s.symbol;
        node.dataset.at = `${s.at[0].toFixed(2)},${s.at[1].toFixed(2)}`;
      } else if (s.kind === "text") {
        node = el("text", { x: s.at[0], y: Y(s.at[1]), fill: s.colour, "font-size": s.size * unit });
        node.textContent = s.label || "";
      } else {
        continue;
      }
      node.dataset.kind = s.kind;
      if (s.legend) node.dataset.legend = s.legend;
      if (s.label && s.kind !== "text") {
        const title = el("title");
        title.textContent = s.label;
        node.appendChild(title);
      }
      svg.appendChild(node);
      if (s.legend && !legends.has(s.legend)) legends.set(s.legend, s);
    }
    container.appendChild(svg);
    if (legendList) {
      for (const [name, s] of legends) {
        const li = document.createElement("li");
        const swatch = document.createElement("span");
        swatch.className = "swatch";
        swatch.style.borderColor = s.colour;
        swatch.style.background = s.fill || "transparent";
        li.append(swatch, document.createTextNode(name));
        legendList.appendChild(li);
      }
    }
  }

  window.mmfScene = { render };
})();
