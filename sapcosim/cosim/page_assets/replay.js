// replay.html: a co-simulated mission, replayed from the data inlined in #replay-data.
// Units: seconds and metres (the network's frame; SVG y is flipped by the #world group).
(function () {
  "use strict";
  var NS = "http://www.w3.org/2000/svg";
  var D = JSON.parse(document.getElementById("replay-data").textContent);
  var svg = document.getElementById("map");
  var slider = document.getElementById("slider");
  var clock = document.getElementById("clock");
  var playButton = document.getElementById("play");
  var speedSelect = document.getElementById("speed");
  var STATUS_COLOR = { open: "#2ca02c", blocked: "#d62728" };
  var SIZE_PX = { ugv: 7, uav: 6, pbp: 4.5, mark: 7, trail: 2.5 };
  var now = 0;
  var playing = false;
  var lastFrame = null;

  function make(name, attrs, parent) {
    var node = document.createElementNS(NS, name);
    Object.keys(attrs).forEach(function (k) { node.setAttribute(k, attrs[k]); });
    if (parent) { parent.appendChild(node); }
    return node;
  }

  // the index of the last entry of the sorted array ts that is <= t (-1 if none)
  function before(ts, t) {
    var lo = 0, hi = ts.length - 1, found = -1;
    while (lo <= hi) {
      var mid = (lo + hi) >> 1;
      if (ts[mid] <= t) { found = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return found;
  }

  // the value of the piecewise linear record (ts, vs) at time t, held before and after it
  function valueAt(ts, vs, i, t) {
    if (i < 0) { return vs[0]; }
    if (i >= ts.length - 1) { return vs[ts.length - 1]; }
    var span = ts[i + 1] - ts[i];
    var f = span > 0 ? (t - ts[i]) / span : 1;
    return vs[i] + f * (vs[i + 1] - vs[i]);
  }

  function fmt(x, digits) { return Number(x).toFixed(digits); }

  // ------------------------------------------------------------------ the map's scale
  function pxPerMetre() {
    var vb = svg.viewBox.baseVal;
    var w = svg.clientWidth || 1, h = svg.clientHeight || 1;
    return Math.min(w / vb.width, h / vb.height);
  }

  // ------------------------------------------------------------------ robots and their trails
  var trails = document.getElementById("trails");
  var progress = document.getElementById("progress");
  var robotLayer = document.getElementById("robots");
  var marks = document.getElementById("marks");
  var legend = document.getElementById("robot-legend");
  var STAR = "M0,-1L0.29,-0.4L0.95,-0.31L0.48,0.15L0.59,0.81L0,0.5L-0.59,0.81L-0.48,0.15" +
    "L-0.95,-0.31L-0.29,-0.4Z";
  var markNodes = [];
  var robots = D.robots.map(function (r) {
    var points = r.t.map(function (_, i) { return r.x[i] + "," + r.y[i]; }).join(" ");
    var dist = [0];
    for (var i = 1; i < r.t.length; i++) {
      dist.push(dist[i - 1] + Math.hypot(r.x[i] - r.x[i - 1], r.y[i] - r.y[i - 1]));
    }
    var path = make("polyline", { points: points, class: "trail " + r.kind,
                                  stroke: r.color }, trails);
    var done = make("polyline", { points: points, class: "trail-done " + r.kind,
                                  stroke: r.color, "data-id": r.id }, progress);
    if (r.start) {
      markNodes.push(make("path", { d: "M-0.7,-0.7H0.7V0.7H-0.7Z", class: "start",
                                     fill: r.color, "data-x": r.start[0], "data-y": r.start[1] },
                          marks));
      markNodes.push(make("path", { d: STAR, class: "goal", fill: r.color,
                                     "data-x": r.goal[0], "data-y": r.goal[1] }, marks));
    }
    var dot = make("circle", { class: "robot " + r.kind, "data-id": r.id, "data-kind": r.kind,
                               fill: r.color, cx: r.x[0], cy: r.y[0] }, robotLayer);
    make("title", {}, dot).textContent = r.id;
    var li = document.createElement("li");
    li.innerHTML = '<span class="swatch ' + (r.kind === "uav" ? "uav" : "dot") + '"></span>';
    li.firstChild.style.background = r.color;
    var source = r.kind === "uav" ? (r.recorded ? " (its flight)" : " (did not fly: at its start)")
      : (r.recorded ? " (from SUMO's FCD)" : " (not in SUMO's FCD: at its start)");
    li.appendChild(document.createTextNode(r.kind.toUpperCase() + " " + r.id.slice(3) + source));
    legend.appendChild(li);
    var arrived = D.events.some(function (e) { return e.robot === r.id && e.event === "goal"; });
    return { data: r, dot: dot, path: path, done: done, dist: dist, arrived: arrived };
  });
  (D.unplaced || []).forEach(function (id) {  // (UAVs with no flight and no known start)
    var li = document.createElement("li");
    li.className = "unplaced";
    li.setAttribute("data-id", id);
    li.textContent = id.slice(0, 3).toUpperCase() + " " + id.slice(3) + " (no flight recorded)";
    legend.appendChild(li);
  });

  function placeRobots(t) {
    robots.forEach(function (r) {
      var d = r.data, i = before(d.t, t);
      var x = valueAt(d.t, d.x, i, t), y = valueAt(d.t, d.y, i, t);
      var driven = valueAt(d.t, r.dist, i, t);
      var state = i < 0 ? "waiting" : (i >= d.t.length - 1 && t > d.t[d.t.length - 1]
        ? (r.arrived ? "arrived" : "stopped") : "moving");
      r.dot.setAttribute("cx", fmt(x, 2));
      r.dot.setAttribute("cy", fmt(y, 2));
      r.dot.setAttribute("data-x", fmt(x, 2));
      r.dot.setAttribute("data-y", fmt(y, 2));
      r.dot.setAttribute("data-state", state);
      r.done.setAttribute("stroke-dasharray", fmt(driven, 2) + " " +
        fmt(r.dist[r.dist.length - 1] + 1, 2));
    });
  }

  // ------------------------------------------------------------------ PBPs
  var pbpLayer = document.getElementById("pbps");
  var pbps = D.pbps.map(function (p) {
    var node = make("circle", { class: "pbp", cx: p.x, cy: p.y, "data-id": p.id,
                                "data-p": p.p, "data-t": p.t === null ? "" : p.t,
                                "data-status": "unknown", fill: p.color }, pbpLayer);
    make("title", {}, node).textContent = "PBP " + p.id + ", p = " + p.p +
      (p.t === null ? ", never observed" : ", " + p.status + " (seen by " + p.by + " at " +
       fmt(p.t, 2) + " s)");
    return { data: p, node: node, shown: "unknown" };
  });

  function colourPbps(t) {
    pbps.forEach(function (p) {
      var status = p.data.t !== null && t >= p.data.t ? p.data.status : "unknown";
      if (status !== p.shown) {
        p.shown = status;
        p.node.setAttribute("data-status", status);
        p.node.setAttribute("fill", STATUS_COLOR[status] || p.data.color);
      }
    });
  }

  // ------------------------------------------------------------------ events
  var eventList = document.getElementById("events");
  var eventTimes = D.events.map(function (e) { return e.t; });
  var eventNodes = D.events.map(function (e) {
    var li = document.createElement("li");
    li.className = "event " + e.event;
    li.setAttribute("data-time", e.t);
    li.setAttribute("data-robot", e.robot);
    li.setAttribute("data-event", e.event);
    li.setAttribute("data-pbp", e.pbp);
    li.setAttribute("tabindex", "0");
    var what = e.event.replace(/_/g, " ") + (e.pbp ? " " + e.pbp : "");
    li.innerHTML = '<span class="time"></span><span class="text"><span class="robot"></span> ' +
      '<span class="what"></span> <span class="status"></span></span>';
    var text = li.children[1];
    li.children[0].textContent = fmt(e.t, 2) + " s";
    text.children[0].textContent = e.robot;
    text.children[1].textContent = what;
    text.children[2].textContent = e.status.replace(/_/g, " ");
    text.children[2].className = "status " + e.status;
    li.addEventListener("click", function () { jumpTo(li, e.t); });
    li.addEventListener("keydown", function (k) { if (k.key === "Enter") { jumpTo(li, e.t); } });
    eventList.appendChild(li);
    return li;
  });
  var pastEvents = 0;
  var selected = null;

  // an event clicked: the slider goes to its time, the event is marked
  function jumpTo(li, t) {
    setPlaying(false);
    if (selected) { selected.classList.remove("selected"); }
    selected = li;
    li.classList.add("selected");
    setTime(t);
  }

  function markEvents(t) {
    var n = before(eventTimes, t) + 1;
    if (n === pastEvents) { return; }
    var lo = Math.min(n, pastEvents), hi = Math.max(n, pastEvents);
    for (var i = lo; i < hi; i++) { eventNodes[i].classList.toggle("past", i < n); }
    if (pastEvents > 0) { eventNodes[pastEvents - 1].classList.remove("current"); }
    if (n > 0) {
      eventNodes[n - 1].classList.add("current");
      if (playing) { eventNodes[n - 1].scrollIntoView({ block: "nearest" }); }
    }
    pastEvents = n;
  }

  // ------------------------------------------------------------------ running cost
  var costBody = document.querySelector("#costs tbody");
  var costCells = robots.filter(function (r) { return r.data.kind === "ugv"; }).map(function (r) {
    var tr = document.createElement("tr");
    tr.setAttribute("data-id", r.data.id);
    tr.innerHTML = '<td></td><td class="cost"></td><td class="final"></td>';
    tr.children[0].textContent = r.data.id;
    tr.children[2].textContent = fmt(r.data.final_cost, 1) + " m";
    costBody.appendChild(tr);
    return { data: r.data, cell: tr.children[1] };
  });
  if (costCells.length > 1) {
    var total = document.createElement("tr");
    total.className = "total";
    total.innerHTML = '<td>team</td><td class="cost"></td><td class="final"></td>';
    total.children[2].textContent = fmt(costCells.reduce(function (s, c) {
      return s + c.data.final_cost; }, 0), 1) + " m";
    costBody.appendChild(total);
  }

  function showCosts(t) {
    var sum = 0;
    costCells.forEach(function (c) {
      var d = c.data, v = valueAt(d.cost_t, d.cost, before(d.cost_t, t), t);
      sum += v;
      c.cell.textContent = fmt(v, 1) + " m";
      c.cell.setAttribute("data-cost", fmt(v, 1));
    });
    if (costCells.length > 1) {
      var cell = costBody.querySelector("tr.total .cost");
      cell.textContent = fmt(sum, 1) + " m";
      cell.setAttribute("data-cost", fmt(sum, 1));
    }
  }

  // ------------------------------------------------------------------ time
  function setTime(t) {
    now = Math.min(Math.max(Number(t) || 0, 0), D.t_end);
    slider.value = now;
    placeRobots(now);
    colourPbps(now);
    markEvents(now);
    showCosts(now);
    clock.textContent = fmt(now, 2) + " s / " + fmt(D.t_end, 2) + " s";
    document.body.setAttribute("data-time", fmt(now, 3));
  }

  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? "pause" : "play";
    playButton.setAttribute("aria-pressed", on ? "true" : "false");
    lastFrame = null;
    if (on) {
      if (now >= D.t_end) { setTime(0); }
      window.requestAnimationFrame(frame);
    }
  }

  function frame(ts) {
    if (!playing) { return; }
    if (lastFrame !== null) {
      var t = now + (ts - lastFrame) / 1000 * Number(speedSelect.value);
      if (t >= D.t_end) { t = D.t_end; setPlaying(false); }
      setTime(t);
    }
    lastFrame = ts;
    if (playing) { window.requestAnimationFrame(frame); }
  }

  slider.addEventListener("input", function () { setTime(slider.value); });
  playButton.addEventListener("click", function () { setPlaying(!playing); });
  document.addEventListener("keydown", function (e) {
    if (e.key === " " && e.target === document.body) { e.preventDefault(); setPlaying(!playing); }
  });

  // ------------------------------------------------------------------ zoom and pan
  var scaleBar = document.getElementById("scalebar-bar");
  var scaleLabel = document.getElementById("scalebar-label");

  function roundLength(m) {
    var k = Math.pow(10, Math.floor(Math.log10(Math.max(m, 1e-3))));
    return [1, 2, 5, 10].map(function (f) { return f * k; })
      .filter(function (v) { return v <= m; }).pop() || k;
  }

  function resize() {
    var s = pxPerMetre();
    robots.forEach(function (r) {
      r.dot.setAttribute("r", fmt(SIZE_PX[r.data.kind] / s, 3));
      r.dot.setAttribute("stroke-width", fmt(1.5 / s, 3));
      r.path.setAttribute("stroke-width", fmt(SIZE_PX.trail * 0.6 / s, 3));
      r.done.setAttribute("stroke-width", fmt(SIZE_PX.trail / s, 3));
    });
    pbps.forEach(function (p) {
      p.node.setAttribute("r", fmt(SIZE_PX.pbp / s, 3));
      p.node.setAttribute("stroke-width", fmt(0.8 / s, 3));
    });
    markNodes.forEach(function (m) {
      m.setAttribute("transform", "translate(" + m.getAttribute("data-x") + "," +
        m.getAttribute("data-y") + ") scale(" + fmt(SIZE_PX.mark / s, 3) + ")");
      m.setAttribute("stroke-width", fmt(1 / SIZE_PX.mark, 3));
    });
    var length = roundLength(120 / s);
    scaleBar.style.width = fmt(length * s, 1) + "px";
    scaleLabel.textContent = length >= 1000 ? length / 1000 + " km" : length + " m";
  }

  var layers = [document.getElementById("ground"), document.getElementById("plan"), svg];
  var mapbox = document.getElementById("mapbox");

  function setView(x, y, w, h) {
    var box = [x, y, w, h].map(function (v) { return fmt(v, 2); }).join(" ");
    layers.forEach(function (layer) { layer.setAttribute("viewBox", box); });
    resize();
  }

  function userPoint(clientX, clientY) {
    var pt = svg.createSVGPoint();
    pt.x = clientX;
    pt.y = clientY;
    return pt.matrixTransform(svg.getScreenCTM().inverse());
  }

  // (the layer on top lets the pointer through: PBPs show their titles; the box pans and zooms)
  mapbox.addEventListener("wheel", function (e) {
    e.preventDefault();
    var vb = svg.viewBox.baseVal, f = Math.exp(Math.max(Math.min(e.deltaY, 200), -200) * 0.002);
    var p = userPoint(e.clientX, e.clientY);
    setView(p.x - (p.x - vb.x) * f, p.y - (p.y - vb.y) * f, vb.width * f, vb.height * f);
  }, { passive: false });

  var drag = null;
  mapbox.addEventListener("pointerdown", function (e) {
    if (e.target.closest && e.target.closest("button")) { return; }
    var vb = svg.viewBox.baseVal;
    drag = { x: e.clientX, y: e.clientY, vx: vb.x, vy: vb.y };
    mapbox.setPointerCapture(e.pointerId);
  });
  mapbox.addEventListener("pointermove", function (e) {
    if (!drag) { return; }
    var vb = svg.viewBox.baseVal, s = pxPerMetre();
    setView(drag.vx - (e.clientX - drag.x) / s, drag.vy - (e.clientY - drag.y) / s,
            vb.width, vb.height);
  });
  mapbox.addEventListener("pointerup", function () { drag = null; });
  mapbox.addEventListener("pointercancel", function () { drag = null; });
  document.getElementById("fit").addEventListener("click", function () {
    var v = svg.getAttribute("data-view").split(" ").map(Number);
    setView(v[0], v[1], v[2], v[3]);
  });
  window.addEventListener("resize", resize);

  if (D.attribution) { svg.setAttribute("data-attribution", D.attribution); }
  resize();
  setTime(0);
  window.replay = { setTime: setTime, time: function () { return now; },
                    play: function () { setPlaying(true); },
                    pause: function () { setPlaying(false); } };
  window.replayReadyMs = performance.now();  // (ms since the navigation started)
  window.requestAnimationFrame(function () {  // (the next frame: the first one drawn)
    window.requestAnimationFrame(function () { window.replayDrawnMs = performance.now(); });
  });
  window.replayReady = true;
}());
