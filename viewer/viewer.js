// The mission page's script (docs/viewer.md). It reads the scenario and plan from the JSON block that
// `rescueplan view` inlined, draws the map in world metres (SVG, y up), moves every vehicle along its timed
// track as the slider or the play button sets the time, and draws the timeline below, its cursor at the
// same time. It loads nothing: the page is one file.
"use strict";
(function () {
  const data = JSON.parse(document.getElementById("mission-data").textContent);
  const scenario = data.scenario;
  const routes = data.routes;
  const NS = "http://www.w3.org/2000/svg";
  // Route colours: distinct on white and from the triage colours of the tasks.
  const PALETTE = ["#1f77b4", "#2ca02c", "#9467bd", "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
                   "#3b4cc0", "#006d5b", "#6a3d9a", "#b15928", "#0b84a5", "#5d8c00", "#a6761d", "#666699"];
  // The triage colours of app/triage_colour.h: critical (>= 9), serious (>= 3), minor.
  const triage = (p) => (p >= 9 ? ["#cc0000", "critical"] : p >= 3 ? ["#ff8c00", "serious"] : ["#73b31a", "minor"]);
  const endS = Math.max(data.end_s, 1);

  const el = (name, attrs, parent) => {
    const e = document.createElementNS(NS, name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  };
  const html = (name, attrs, parent, text) => {
    const e = document.createElement(name);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  };
  const clock = (s) => {
    const t = Math.max(0, Math.round(s));
    const h = Math.floor(t / 3600), m = Math.floor((t % 3600) / 60), sec = t % 60;
    const two = (n) => String(n).padStart(2, "0");
    return h > 0 ? `${h}:${two(m)}:${two(sec)}` : `${m}:${two(sec)}`;
  };
  const seconds = (s) => `${s.toFixed(1)} s (${clock(s)})`;
  // A quantity from the files for a person: at most three decimals (3.8, not 3.8000000000000003).
  const amount = (x) => String(Number(x.toFixed(3)));
  const colourOf = (k) => PALETTE[k % PALETTE.length];

  // Which route serves each task, and when.
  const served = scenario.tasks.map(() => null);
  routes.forEach((r, k) => r.tasks.forEach((task, i) => {
    served[task] = {route: k, stop: i, arrival: r.arrivals.length ? r.arrivals[i] : null,
                    late: r.late.length ? r.late[i] : false, sortie: r.sortie_of[i]};
  }));

  // ---- header ----------------------------------------------------------------------------------------
  const plan = data.plan;
  document.getElementById("title").textContent = `${scenario.name}: ${plan.status}` +
      (plan.method.allocation ? ` (${[plan.method.allocation, plan.method.sequencing, plan.method.paths,
                                       plan.method.smoothing].filter((x) => x).join(" / ")})` : "");
  const summary = document.getElementById("summary");
  const lateCount = served.filter((s) => s && s.late).length;
  const unservedCount = served.filter((s) => !s).length;
  const parts = [`${scenario.tasks.length} tasks`, `${routes.length} routes`,
                 `makespan ${clock(plan.summary.makespan_s)}`,
                 `distance ${(plan.summary.total_distance_m / 1000).toFixed(2)} km`];
  if (plan.summary.weighted_latency_s !== undefined)
    parts.push(`weighted latency ${(plan.summary.weighted_latency_s / 60).toFixed(1)} min`);
  if (plan.method.objective) parts.push(`objective ${plan.method.objective}`);
  const timings = [...new Set(routes.map((r) => r.timing))];
  if (timings.length) parts.push(`timed by ${timings.join(" and ")}`);
  summary.textContent = parts.join(" \u00b7 ") + " \u00b7 ";
  const verdict = html("span", {class: data.validation.valid && !lateCount ? "good" : "bad"}, summary,
                       data.validation.valid ? "valid" : `${data.validation.violations.length} violation(s)`);
  verdict.id = "verdict";
  if (lateCount) html("span", {class: "bad"}, summary, ` \u00b7 ${lateCount} late task(s)`);
  if (unservedCount) html("span", {class: "bad"}, summary, ` \u00b7 ${unservedCount} unserved task(s)`);
  if (plan.reason) html("span", {}, summary, ` \u00b7 ${plan.reason}`);

  // ---- map -------------------------------------------------------------------------------------------
  const map = document.getElementById("map");
  const [[xmin, ymin], [xmax, ymax]] = scenario.bounds;
  // The first view frames what there is to see (base, tasks, obstacles, routes), not the whole bounds, which
  // are often far larger than the mission; the bounds are drawn, and reached by zooming out.
  const extent = [Infinity, Infinity, -Infinity, -Infinity];
  const include = (x, y, r = 0) => {
    extent[0] = Math.min(extent[0], x - r); extent[1] = Math.min(extent[1], y - r);
    extent[2] = Math.max(extent[2], x + r); extent[3] = Math.max(extent[3], y + r);
  };
  include(scenario.base[0], scenario.base[1]);
  for (const t of scenario.tasks) include(t.position[0], t.position[1]);
  for (const o of scenario.obstacles) include(o.center[0], o.center[1], o.radius + scenario.safety_distance);
  for (const r of routes) for (const p of r.track) include(p[0], p[1]);
  const [cx0, cy0] = [Math.max(extent[0], xmin), Math.max(extent[1], ymin)];
  const [cx1, cy1] = [Math.min(extent[2], xmax), Math.min(extent[3], ymax)];
  const pad = 0.05 * Math.max(cx1 - cx0, cy1 - cy0, 1);
  // y is flipped by the world group, so the view box spans -ymax .. -ymin.
  const home = [cx0 - pad, -cy1 - pad, cx1 - cx0 + 2 * pad, cy1 - cy0 + 2 * pad];
  let view = home.slice();
  const setView = () => map.setAttribute("viewBox", view.join(" "));
  setView();
  map.setAttribute("preserveAspectRatio", "xMidYMid meet");
  const world = el("g", {id: "world", transform: "scale(1,-1)"}, map);
  el("rect", {class: "bounds", x: xmin, y: ymin, width: xmax - xmin, height: ymax - ymin}, world);

  const obstacleLayer = el("g", {id: "obstacles"}, world);
  const marginMarks = [];
  scenario.obstacles.forEach((o, i) => {
    const kind = o.blocks === "all" ? "no-fly" : "ground-only";
    if (scenario.safety_distance > 0)
      marginMarks.push(el("circle", {class: `margin ${kind}`, cx: o.center[0], cy: o.center[1],
                                     r: o.radius + scenario.safety_distance}, obstacleLayer));
    // An obstacle of a replanned plan's events ("from": when it appeared) is marked apart.
    const appears = o.from !== undefined;
    const c = el("circle", {class: `obstacle ${kind}${appears ? " appears" : ""}`, cx: o.center[0], cy: o.center[1],
                            r: o.radius, "data-obstacle": i}, obstacleLayer);
    el("title", {}, c).textContent = `obstacle ${i + 1}: ${kind === "no-fly" ? "blocks every vehicle"
        : "blocks ground vehicles only"}, radius ${amount(o.radius)} m` + (appears ? `, from ${seconds(o.from)}` : "");
  });

  const routeLayer = el("g", {id: "routes"}, world);
  const doneLayer = el("g", {id: "routes-done"}, world);
  const routePaths = [], donePaths = [];
  // Per route: the cumulative length along its track, to draw the part already travelled.
  const cumulative = routes.map((r) => {
    const c = [0];
    for (let i = 1; i < r.track.length; ++i)
      c.push(c[i - 1] + Math.hypot(r.track[i][0] - r.track[i - 1][0], r.track[i][1] - r.track[i - 1][1]));
    return c;
  });
  routes.forEach((r, k) => {
    const d = r.track.map((p, i) => `${i ? "L" : "M"}${p[0]} ${p[1]}`).join("");
    const attrs = {class: `route ${r.kind}`, d: d || "M0 0", stroke: colourOf(k), "data-vehicle": r.vehicle};
    routePaths.push(el("path", attrs, routeLayer));
    donePaths.push(el("path", {class: "route-done", d: d || "M0 0", stroke: colourOf(k),
                               "data-vehicle": r.vehicle}, doneLayer));
  });

  const base = el("rect", {class: "base"}, world);
  el("title", {}, base).textContent = `base (${scenario.base[0]}, ${scenario.base[1]})`;

  const taskLayer = el("g", {id: "tasks"}, world);
  const taskMarks = scenario.tasks.map((t, i) => {
    const s = served[i];
    const cls = ["task"];
    if (!s) cls.push("unserved");
    if (s && s.late) cls.push("late");
    if (t.known_from !== undefined) cls.push("new");
    return el("circle", {class: cls.join(" "), cx: t.position[0], cy: t.position[1], fill: triage(t.priority)[0],
                         "data-task": t.id, "data-index": i}, taskLayer);
  });

  const markerLayer = el("g", {id: "vehicles"}, world);
  const markers = routes.map((r, k) => {
    const m = r.kind === "ground"
        ? el("rect", {class: "vehicle-marker ground", fill: colourOf(k), "data-vehicle": r.vehicle}, markerLayer)
        : el("circle", {class: "vehicle-marker air", fill: colourOf(k), "data-vehicle": r.vehicle}, markerLayer);
    return m;
  });

  // Marks keep their size on screen: their world sizes follow the zoom.
  let unit = 1;  // world metres per CSS pixel
  let markerHalf = 6;
  const rescale = () => {
    const ctm = world.getScreenCTM();
    if (!ctm || !ctm.a) return;
    unit = 1 / Math.abs(ctm.a);
    const u = unit;
    map.querySelector(".bounds").setAttribute("stroke-width", u);
    for (const m of marginMarks) { m.setAttribute("stroke-width", u); m.setAttribute("stroke-dasharray", `${4 * u} ${3 * u}`); }
    for (const o of obstacleLayer.querySelectorAll(".obstacle")) {
      o.setAttribute("stroke-width", 1.2 * u);
      if (o.classList.contains("ground-only")) o.setAttribute("stroke-dasharray", `${6 * u} ${3 * u}`);
    }
    const many = scenario.tasks.length > 300;
    routePaths.forEach((p, k) => {
      p.setAttribute("stroke-width", (many ? 1.5 : 2.5) * u);
      p.setAttribute("stroke-dasharray", routes[k].kind === "ground" ? `${7 * u} ${4 * u}` : "none");
    });
    donePaths.forEach((p) => p.setAttribute("stroke-width", (many ? 2 : 3) * u));
    const r = (many ? 3 : 5) * u;
    for (const t of taskMarks) {
      t.setAttribute("r", t.classList.contains("late") ? r * 1.3 : r);
      t.setAttribute("stroke-width", (t.classList.contains("late") ? 2.5 : 1) * u);
    }
    base.setAttribute("x", scenario.base[0] - 6 * u);
    base.setAttribute("y", scenario.base[1] - 6 * u);
    base.setAttribute("width", 12 * u);
    base.setAttribute("height", 12 * u);
    markerHalf = (many ? 5 : 7) * u;
    markers.forEach((m) => {
      m.setAttribute("stroke-width", 1.5 * u);
      if (m.tagName === "rect") { m.setAttribute("width", 2 * markerHalf); m.setAttribute("height", 2 * markerHalf); }
      else m.setAttribute("r", markerHalf);
    });
    placeMarkers();
  };

  // ---- time ------------------------------------------------------------------------------------------
  // The last track sample at or before t, by bisection: tracks are sorted by time.
  const sampleBefore = (track, t) => {
    let lo = 0, hi = track.length - 1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (track[mid][2] <= t) lo = mid; else hi = mid;
    }
    return lo;
  };
  // Where a vehicle is at time t, and how far along its track: straight between two samples.
  const stateAt = (k, t) => {
    const track = routes[k].track, c = cumulative[k];
    if (!track.length) return {x: scenario.base[0], y: scenario.base[1], along: 0};
    const last = track.length - 1;
    if (t <= track[0][2]) return {x: track[0][0], y: track[0][1], along: 0};
    if (t >= track[last][2]) return {x: track[last][0], y: track[last][1], along: c[last]};
    const i = sampleBefore(track, t), a = track[i], b = track[i + 1];
    const span = b[2] - a[2], f = span > 0 ? (t - a[2]) / span : 1;
    return {x: a[0] + f * (b[0] - a[0]), y: a[1] + f * (b[1] - a[1]), along: c[i] + f * (c[i + 1] - c[i])};
  };

  let now = 0;
  const slider = document.getElementById("time-slider");
  const label = document.getElementById("time-label");
  slider.max = endS;
  const placeMarkers = () => {
    routes.forEach((r, k) => {
      const s = stateAt(k, now);
      const m = markers[k];
      if (m.tagName === "rect") { m.setAttribute("x", s.x - markerHalf); m.setAttribute("y", s.y - markerHalf); }
      else { m.setAttribute("cx", s.x); m.setAttribute("cy", s.y); }
      // The travelled part: a dash as long as the distance covered, then a gap longer than the track.
      const total = cumulative[k][cumulative[k].length - 1] || 0;
      donePaths[k].setAttribute("stroke-dasharray", `${s.along} ${total + 1}`);
    });
  };
  const setTime = (t) => {
    now = Math.min(Math.max(Number(t) || 0, 0), endS);
    if (Number(slider.value) !== now) slider.value = now;
    label.textContent = `t = ${clock(now)} (${now.toFixed(1)} s) / ${clock(endS)}`;
    placeMarkers();
    moveGanttCursor();
  };
  slider.addEventListener("input", () => { stopPlaying(); setTime(slider.value); });

  // Play: mission seconds per real second, chosen so that the whole mission plays in about 30 s.
  const speed = document.getElementById("speed");
  const speeds = [1, 5, 10, 30, 60, 120, 300, 600, 1800];
  let best = speeds[0];
  for (const s of speeds) if (Math.abs(Math.log(s / (endS / 30))) < Math.abs(Math.log(best / (endS / 30)))) best = s;
  for (const s of speeds) {
    const o = html("option", {value: s}, speed, `${s}\u00d7`);
    if (s === best) o.selected = true;
  }
  const play = document.getElementById("play");
  let playing = false, lastFrame = 0;
  const frame = (stamp) => {
    if (!playing) return;
    const dt = lastFrame ? (stamp - lastFrame) / 1000 : 0;
    lastFrame = stamp;
    setTime(now + dt * Number(speed.value));
    if (now >= endS) { stopPlaying(); return; }
    requestAnimationFrame(frame);
  };
  function stopPlaying() {
    playing = false;
    play.innerHTML = "&#9654; play";
    play.setAttribute("aria-label", "play");
  }
  play.addEventListener("click", () => {
    if (playing) { stopPlaying(); return; }
    if (now >= endS) setTime(0);
    playing = true;
    lastFrame = 0;
    play.innerHTML = "&#10074;&#10074; pause";
    play.setAttribute("aria-label", "pause");
    requestAnimationFrame(frame);
  });

  document.addEventListener("keydown", (e) => {
    if (e.key !== " " || e.target.tagName === "SELECT" || e.target.tagName === "BUTTON") return;
    e.preventDefault();
    play.click();
  });

  // ---- hover -----------------------------------------------------------------------------------------
  const tooltip = document.getElementById("tooltip");
  const panel = document.getElementById("map-panel");
  const showTooltip = (event, lines) => {
    tooltip.replaceChildren();
    for (const [text, cls] of lines) html("div", cls ? {class: cls} : {}, tooltip, text);
    tooltip.hidden = false;
    const box = panel.getBoundingClientRect();
    let x = event.clientX - box.left + 14, y = event.clientY - box.top + 14;
    const w = tooltip.offsetWidth, h = tooltip.offsetHeight;
    if (x + w > box.width) x = Math.max(0, event.clientX - box.left - w - 14);
    if (y + h > box.height) y = Math.max(0, event.clientY - box.top - h - 14);
    tooltip.style.left = `${x}px`;
    tooltip.style.top = `${y}px`;
  };
  const taskLines = (i) => {
    const t = scenario.tasks[i], s = served[i];
    const [, level] = triage(t.priority);
    const lines = [[`${t.id}`, "id"], [`priority ${amount(t.priority)} (${level})`],
                   [`demand ${amount(t.demand)} kg` + (t.service_time ? `, service ${amount(t.service_time)} s` : "")],
                   [t.deadline === null ? "no deadline" : `deadline ${seconds(t.deadline)}`]];
    if (t.known_from !== undefined) lines.push([`new task, known from ${seconds(t.known_from)}`]);
    if (t.cancelled !== undefined) lines.push([`cancelled at ${seconds(t.cancelled)}`]);
    if (!s) { lines.push(["not served by any route", "late"]); return lines; }
    const r = routes[s.route];
    lines.push([s.arrival === null ? "arrival unknown (not on the path)" : `arrival ${seconds(s.arrival)}`, "arrival"]);
    lines.push([`vehicle ${r.vehicle}, stop ${s.stop + 1} of ${r.tasks.length}` +
                (r.sorties.length > 1 ? `, sortie ${s.sortie + 1} of ${r.sorties.length}` : "")]);
    if (s.late) lines.push([`late by ${(s.arrival - t.deadline).toFixed(1)} s`, "late"]);
    return lines;
  };
  taskLayer.addEventListener("mouseover", (e) => {
    const i = e.target.getAttribute("data-index");
    if (i === null) return;
    showTooltip(e, taskLines(Number(i)));
  });
  taskLayer.addEventListener("mousemove", (e) => {
    const i = e.target.getAttribute("data-index");
    if (i !== null) showTooltip(e, taskLines(Number(i)));
  });
  taskLayer.addEventListener("mouseout", () => { tooltip.hidden = true; });

  // A vehicle's marker: where it is in its route at the current time.
  const vehicleLines = (k) => {
    const r = routes[k];
    const lines = [[r.vehicle, "id"], [`${r.kind === "ground" ? "UGV" : "UAV"}, ${r.tasks.length} task(s)` +
                   (r.sorties.length > 1 ? ` in ${r.sorties.length} sorties` : "")]];
    const next = r.arrivals.findIndex((a) => a > now);
    const track = r.track;
    if (!track.length || now >= track[track.length - 1][2]) lines.push([`back at the base at ${seconds(r.duration_s)}`]);
    else if (next >= 0) lines.push([`next: ${scenario.tasks[r.tasks[next]].id} at ${seconds(r.arrivals[next])}`]);
    else lines.push([`returning, back at ${seconds(r.duration_s)}`]);
    lines.push([`distance ${(r.distance_m / 1000).toFixed(2)} km, load ${amount(r.load_kg)} kg`]);
    for (const n of r.notes) lines.push([n]);
    return lines;
  };
  markerLayer.addEventListener("mousemove", (e) => {
    const k = markers.indexOf(e.target);
    if (k >= 0) showTooltip(e, vehicleLines(k));
  });
  markerLayer.addEventListener("mouseout", () => { tooltip.hidden = true; });

  // ---- zoom and pan ----------------------------------------------------------------------------------
  const toUser = (event) => {
    const p = map.createSVGPoint();
    p.x = event.clientX;
    p.y = event.clientY;
    return p.matrixTransform(map.getScreenCTM().inverse());
  };
  map.addEventListener("wheel", (e) => {
    e.preventDefault();
    const p = toUser(e), f = Math.exp(Math.sign(e.deltaY) * 0.15);
    view = [p.x - (p.x - view[0]) * f, p.y - (p.y - view[1]) * f, view[2] * f, view[3] * f];
    setView();
    rescale();
  }, {passive: false});
  let drag = null;
  map.addEventListener("mousedown", (e) => {
    drag = {start: toUser(e), view: view.slice()};
    map.classList.add("dragging");
  });
  window.addEventListener("mousemove", (e) => {
    if (!drag) return;
    const p = toUser(e);
    view[0] -= p.x - drag.start.x;
    view[1] -= p.y - drag.start.y;
    setView();
  });
  window.addEventListener("mouseup", () => { drag = null; map.classList.remove("dragging"); });
  map.addEventListener("dblclick", () => { view = home.slice(); setView(); rescale(); });

  // ---- legend ----------------------------------------------------------------------------------------
  const legend = document.getElementById("legend");
  const swatch = (label, draw) => {
    const li = html("li", {}, legend);
    const s = el("svg", {width: 28, height: 16, viewBox: "0 0 28 16"}, li);
    draw(s);
    html("span", {}, li, label);
  };
  swatch("no-fly obstacle (blocks all)", (s) => el("circle", {cx: 14, cy: 8, r: 6, class: "obstacle no-fly"}, s));
  swatch("ground-only obstacle (UAVs fly over)", (s) =>
    el("circle", {cx: 14, cy: 8, r: 6, class: "obstacle ground-only", "stroke-dasharray": "3 2"}, s));
  if (scenario.safety_distance > 0)
    swatch(`safety margin (${amount(scenario.safety_distance)} m)`, (s) =>
      el("circle", {cx: 14, cy: 8, r: 6, class: "margin", "stroke-dasharray": "2 2"}, s));
  for (const p of [9, 3, 1])
    swatch(`task, ${triage(p)[1]}`, (s) => el("circle", {cx: 14, cy: 8, r: 5, fill: triage(p)[0], stroke: "#333"}, s));
  swatch("late task (red ring)", (s) =>
    el("circle", {cx: 14, cy: 8, r: 5, fill: "#ff8c00", stroke: "#d00", "stroke-width": 2.5}, s));
  swatch("unserved task", (s) => el("circle", {cx: 14, cy: 8, r: 5, fill: "#fff", stroke: "#333"}, s));
  if (scenario.tasks.some((t) => t.known_from !== undefined))
    swatch("new task, known during the mission (blue ring)", (s) =>
      el("circle", {cx: 14, cy: 8, r: 5, fill: "#ff8c00", stroke: "#0a5bd6", "stroke-width": 2.5}, s));
  if (scenario.obstacles.some((o) => o.from !== undefined))
    swatch("obstacle appearing during the mission", (s) => el("circle", {cx: 14, cy: 8, r: 6, class: "obstacle appears"}, s));
  swatch("base", (s) => el("rect", {x: 9, y: 3, width: 10, height: 10, class: "base"}, s));
  swatch("UAV (route solid)", (s) => {
    el("line", {x1: 0, y1: 8, x2: 28, y2: 8, stroke: PALETTE[0], "stroke-width": 2, "stroke-opacity": 0.5}, s);
    el("circle", {cx: 14, cy: 8, r: 5, fill: PALETTE[0], stroke: "#fff"}, s);
  });
  swatch("UGV (route dashed)", (s) => {
    el("line", {x1: 0, y1: 8, x2: 28, y2: 8, stroke: PALETTE[1], "stroke-width": 2, "stroke-dasharray": "5 3",
                "stroke-opacity": 0.5}, s);
    el("rect", {x: 9, y: 3, width: 10, height: 10, fill: PALETTE[1], stroke: "#fff"}, s);
  });
  swatch("travelled so far", (s) => el("line", {x1: 0, y1: 8, x2: 28, y2: 8, stroke: "#333", "stroke-width": 3}, s));

  // ---- vehicles: show or hide ------------------------------------------------------------------------
  const list = document.getElementById("vehicle-list");
  const toggles = [];
  const setShown = (k, shown) => {
    toggles[k].checked = shown;
    for (const e of [routePaths[k], donePaths[k], markers[k]]) e.classList.toggle("hidden", !shown);
    if (ganttRows[k]) ganttRows[k].classList.toggle("gantt-hidden", !shown);
  };
  routes.forEach((r, k) => {
    const li = html("li", {}, list);
    const lab = html("label", {}, li);
    const box = html("input", {type: "checkbox", "data-vehicle": r.vehicle}, lab);
    box.checked = true;
    toggles.push(box);
    html("span", {class: "swatch", style: `background:${colourOf(k)}`}, lab);
    html("span", {}, lab, r.vehicle);
    html("span", {class: "detail"}, lab, `${r.tasks.length} task(s)` +
         (r.sorties.length > 1 ? `, ${r.sorties.length} sorties` : "") + `, ${clock(r.duration_s)}`);
    box.addEventListener("change", () => setShown(k, box.checked));
  });
  const busy = new Set(routes.map((r) => r.vehicle));
  const idle = [];
  for (const v of scenario.vehicle_types)
    for (let i = 1; i <= v.count; ++i) if (!busy.has(`${v.name}-${i}`)) idle.push(`${v.name}-${i}`);
  if (idle.length)
    html("li", {class: "detail", id: "idle-vehicles"}, list, `idle (no route): ${idle.length > 12
        ? `${idle.slice(0, 12).join(", ")} and ${idle.length - 12} more` : idle.join(", ")}`);
  document.getElementById("show-all").addEventListener("click", () => routes.forEach((r, k) => setShown(k, true)));
  document.getElementById("show-none").addEventListener("click", () => routes.forEach((r, k) => setShown(k, false)));

  // ---- validator's findings --------------------------------------------------------------------------
  const findings = document.getElementById("findings");
  const shownFindings = 40;
  if (data.validation.valid) html("div", {}, findings, "valid: every check passed");
  data.validation.violations.slice(0, shownFindings).forEach((v) =>
    html("div", {class: "violation"}, findings, `${v.code} ${v.vehicle} ${v.where}: ${v.message}`));
  if (data.validation.violations.length > shownFindings)
    html("div", {}, findings, `and ${data.validation.violations.length - shownFindings} more violation(s)`);
  data.validation.warnings.slice(0, 10).forEach((v) =>
    html("div", {class: "warning"}, findings, `warning: ${v.code} ${v.vehicle} ${v.where}: ${v.message}`));
  if (data.validation.warnings.length > 10)
    html("div", {}, findings, `and ${data.validation.warnings.length - 10} more warning(s)`);

  // ---- timeline (Gantt) ------------------------------------------------------------------------------
  const gantt = document.getElementById("gantt");
  const ganttRows = [];
  // The time axis is above the rows, so that it shows without scrolling past a large fleet's rows.
  const rowH = routes.length > 40 ? 14 : 22, left = 96, right = 18, top = 34, bottom = 6;
  let ganttX = (t) => t;
  let cursor = null;
  function moveGanttCursor() {
    if (!cursor) return;
    const x = ganttX(now);
    cursor.setAttribute("x1", x);
    cursor.setAttribute("x2", x);
  }
  const drawGantt = () => {
    gantt.replaceChildren();
    ganttRows.length = 0;
    const width = Math.max(gantt.clientWidth || gantt.parentNode.clientWidth, 300);
    const height = top + rowH * routes.length + bottom;
    gantt.setAttribute("viewBox", `0 0 ${width} ${height}`);
    gantt.setAttribute("height", height);
    const plotW = width - left - right;
    ganttX = (t) => left + (t / endS) * plotW;
    gantt.dataset.plotLeft = left;
    gantt.dataset.plotWidth = plotW;
    gantt.dataset.endS = endS;
    const back = el("g", {}, gantt);
    routes.forEach((r, k) => el("rect", {class: "gantt-row", x: 0, y: top + k * rowH, width, height: rowH}, back));
    // Minutes on a 1-2-5 step giving about ten ticks.
    const spanMin = endS / 60;
    let step = Math.pow(10, Math.floor(Math.log10(Math.max(spanMin, 1e-3) / 10)));
    for (const m of [1, 2, 5, 10]) if (spanMin / (m * step) <= 10) { step *= m; break; }
    const axisY = top + rowH * routes.length;
    for (let m = 0; m * 60 <= endS + 1e-9; m += step) {
      const x = ganttX(m * 60);
      el("line", {class: "gantt-grid", x1: x, x2: x, y1: top - 4, y2: axisY}, gantt);
      el("text", {class: "gantt-tick-label", x, y: top - 7, "text-anchor": "middle"}, gantt).textContent =
          `${Number(m.toFixed(6))}`;
    }
    el("text", {class: "gantt-tick-label", x: left - 6, y: top - 7, "text-anchor": "end"}, gantt)
        .textContent = "time (min)";
    el("text", {class: "gantt-tick-label", x: left + plotW, y: 11, "text-anchor": "end"}, gantt)
        .textContent = "click to jump to a time";
    routes.forEach((r, k) => {
      const y = top + k * rowH;
      const g = el("g", {class: "gantt-vehicle", "data-vehicle": r.vehicle}, gantt);
      ganttRows.push(g);
      el("text", {class: "gantt-label", x: left - 6, y: y + rowH * 0.7, "text-anchor": "end"}, g).textContent = r.vehicle;
      r.sorties.forEach(([a, b], s) => {
        const bar = el("rect", {class: "sortie", x: ganttX(a), y: y + 3, width: Math.max(ganttX(b) - ganttX(a), 1),
                                height: rowH - 6, fill: colourOf(k), stroke: colourOf(k)}, g);
        el("title", {}, bar).textContent = `${r.vehicle} sortie ${s + 1}: ${clock(a)} to ${clock(b)}`;
      });
      r.tasks.forEach((task, i) => {
        const t = scenario.tasks[task];
        if (i >= r.arrivals.length) return;
        const a = r.arrivals[i], x = ganttX(a);
        if (t.deadline !== null) {
          const d = ganttX(Math.min(t.deadline, endS));
          el("path", {class: "deadline", d: `M${d - 4} ${y + 1}L${d + 4} ${y + 1}L${d} ${y + 7}Z`}, g);
          if (r.late[i]) el("line", {class: "late-line", x1: d, x2: x, y1: y + 3, y2: y + 3}, g);
        }
        const tick = el("line", {class: "arrival", x1: x, x2: x, y1: y + 1, y2: y + rowH - 1,
                                 stroke: triage(t.priority)[0]}, g);
        el("title", {}, tick).textContent = `${t.id}: arrival ${seconds(a)}` +
            (t.deadline !== null ? `, deadline ${seconds(t.deadline)}` : "") + (r.late[i] ? " (late)" : "");
      });
      if (toggles[k] && !toggles[k].checked) g.classList.add("gantt-hidden");
    });
    cursor = el("line", {id: "gantt-cursor", y1: top - 18, y2: axisY}, gantt);
    moveGanttCursor();
  };
  gantt.addEventListener("click", (e) => {
    const box = gantt.getBoundingClientRect();
    const scale = box.width / Number(gantt.viewBox.baseVal.width || box.width);
    const x = (e.clientX - box.left) / scale;
    const plotW = Number(gantt.dataset.plotWidth);
    if (x < left || x > left + plotW) return;
    stopPlaying();
    setTime(((x - left) / plotW) * endS);
  });

  // ---- start -----------------------------------------------------------------------------------------
  drawGantt();
  rescale();
  setTime(0);
  let resizeQueued = false;
  window.addEventListener("resize", () => {
    if (resizeQueued) return;
    resizeQueued = true;
    requestAnimationFrame(() => { resizeQueued = false; drawGantt(); rescale(); });
  });
  // For scripts driving the page (the browser test, a recording): the time, read-only, and a ready flag.
  window.rescueplanViewer = {time: () => now, endS, ready: true};
})();
