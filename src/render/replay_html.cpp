#include "gaplan/render/replay_html.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <unordered_set>

#include "command_arrows.hpp"
#include "palette.hpp"
#include "svg.hpp"

namespace gaplan {
namespace {

using svg::num;

// Above this many obstacle positions the page keeps only the obstacles the robot saw.
constexpr long long kMaxObstaclePositions = 2'500'000;

// A JavaScript string literal that is also safe inside <script>.
std::string jsString(std::string_view s) {
  std::string o = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (c == '<' || c == '>' || c == '&' || u < 0x20) {
      o += fmt::format("\\u{:04x}", u);
    } else {
      o += c;
    }
  }
  return o + "\"";
}

std::string base64(const std::vector<unsigned char>& in) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const unsigned v = (in[i] << 16) | ((i + 1 < in.size() ? in[i + 1] : 0) << 8) |
                       (i + 2 < in.size() ? in[i + 2] : 0);
    o += kAlphabet[(v >> 18) & 63];
    o += kAlphabet[(v >> 12) & 63];
    o += i + 1 < in.size() ? kAlphabet[(v >> 6) & 63] : '=';
    o += i + 2 < in.size() ? kAlphabet[v & 63] : '=';
  }
  return o;
}

std::string point(Vec2 p) { return fmt::format("[{},{}]", num(p.x, 3), num(p.y, 3)); }

// A CSS gradient's stops from a colour map, eleven of them.
template <class Colour>
std::string gradientStops(Colour colour) {
  std::string o;
  for (int i = 0; i <= 10; ++i)
    o += fmt::format("{}{} {}%", i ? ", " : "", colour(i / 10.0), i * 10);
  return o;
}

// The world's static geometry for the page, or null: the grid as runs of occupied
// cells per row ([row, first, past-last]), polygons as flat [x0, y0, x1, y1, ...].
std::string staticsJson(const World& w) {
  if (!w.hasStatics()) return "null";
  const StaticMap& m = *w.statics;
  const OccupancyGrid& g = m.grid;
  std::string o =
      fmt::format("{{\"origin\":{},\"res\":{},\"rows\":[", point(g.origin), num(g.resolution, 6));
  bool first = true;
  g.forEachRun([&](int y, int x, int x1) {
    o += fmt::format("{}[{},{},{}]", first ? "" : ",", y, x, x1);
    first = false;
  });
  o += "],\"polygons\":[";
  for (std::size_t i = 0; i < m.polygons.size(); ++i) {
    o += i ? ",[" : "[";
    const auto& v = m.polygons[i].vertices;
    for (std::size_t k = 0; k < v.size(); ++k)
      o += fmt::format("{}{},{}", k ? "," : "", num(v[k].x, 3), num(v[k].y, 3));
    o += "]";
  }
  return o + "]}";
}

constexpr const char* kPage = R"HTML(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>@TITLE@</title>
<style>
body { font-family: DejaVu Sans, Helvetica, Arial, sans-serif; margin: 16px; color: #222; }
h1 { font-size: 18px; margin: 0 0 4px 0; }
#summary { color: #555; margin-bottom: 8px; }
#controls { display: flex; flex-wrap: wrap; gap: 8px; align-items: center; margin-bottom: 8px; }
#controls button { min-width: 56px; }
#time { width: 320px; }
#plot { position: relative; display: inline-block; padding: 8px 16px 44px 56px; }
canvas { display: block; border: 1px solid #333; background: @C_world@; }
#axes { position: absolute; left: 0; top: 0; overflow: visible; pointer-events: none; font-size: 12px; }
#map-key { margin: 6px 0; font-size: 12px; }
#map-key .bar { display: inline-block; width: 160px; height: 12px; vertical-align: middle; border: 1px solid #333;
  margin: 0 6px; background: linear-gradient(to right, @HEAT_STOPS@); }
#status { font-variant-numeric: tabular-nums; min-width: 16em; }
#legend span { margin-right: 14px; }
.sw { display: inline-block; width: 12px; height: 12px; vertical-align: middle; margin-right: 4px; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="summary"></div>
<div id="controls">
  <button id="play" type="button">Play</button>
  <button id="pause" type="button">Pause</button>
  <button id="back" type="button">&#9664; Step</button>
  <button id="step" type="button">Step &#9654;</button>
  <input id="time" type="range" min="0" max="0" value="0" aria-label="time">
  <label>speed <select id="speed"><option value="5">5/s</option><option value="15" selected>15/s</option><option value="40">40/s</option><option value="120">120/s</option></select></label>
  <label><input id="show-plan" type="checkbox" checked> planned path</label>
  <label><input id="show-sensor" type="checkbox" checked> sensor range</label>
  <label><input id="show-map" type="checkbox"> cost map</label>
  @BELIEF_TOGGLE@
  <span id="status"></span>
</div>
<div id="plot"><canvas id="view" width="720" height="720"></canvas><svg id="axes" xmlns="http://www.w3.org/2000/svg"></svg></div>
<div id="map-key" hidden>cost map of the step's plan (log scale): 0<span class="bar"></span><span id="map-max"></span></div>
<div id="legend">
  <span><i class="sw" style="background:@C_start@"></i>start</span>
  <span><i class="sw" style="background:@C_goal@"></i>goal</span>
  <span><i class="sw" style="background:linear-gradient(to right, @VIRIDIS_STOPS@)"></i>robot and its path (colour: time)</span>
  <span><i class="sw" style="background:@C_plan@"></i>planned path</span>
  <span><i class="sw" style="background:@C_heading@"></i>heading</span>
  <span><i class="sw" style="background:@C_command@"></i>commanded velocity (x @ARROW_SECONDS@ s: now, and on the path every @ARROW_EVERY@ steps and where it changed sharply)</span>
  <span><i class="sw" style="background:@C_obstacleSeen@"></i>obstacle in sensor range</span>
  <span><i class="sw" style="background:@C_obstacle@"></i>other obstacle</span>
  <span><i class="sw" style="border:2px solid @C_contact@;box-sizing:border-box"></i>contact</span>
  @STATIC_LEGEND@
  @BELIEF_LEGEND@
</div>
<script>
"use strict";
const DATA = @DATA@;
(function () {
  const D = DATA;
  const n = D.robot.length - 1;  // frames 0..n; frame k is the start of step k
  const canvas = document.getElementById("view");
  const ctx = canvas.getContext("2d");
  const slider = document.getElementById("time");
  const status = document.getElementById("status");
  const showPlan = document.getElementById("show-plan");
  const showSensor = document.getElementById("show-sensor");
  const showMap = document.getElementById("show-map");
  const showBelief = document.getElementById("show-belief");  // null with exact sensing
  document.getElementById("title").textContent = D.title;
  document.getElementById("summary").textContent = D.summary;
  slider.max = String(n);
  if (D.maps.length === 0) { showMap.disabled = true; showMap.parentElement.title = "no cost maps in this file"; }

  const C = D.colours;
  const W = D.world.max[0] - D.world.min[0], H = D.world.max[1] - D.world.min[1];
  const scale = Math.min(canvas.width / W, canvas.height / H);
  canvas.height = Math.ceil(H * scale);
  const X = (x) => (x - D.world.min[0]) * scale;
  const Y = (y) => canvas.height - (y - D.world.min[1]) * scale;
  // The robot's colour at frame k: the SVG picture's time colours (svg::viridis).
  const timeColour = (k) => D.viridis[Math.round((n > 0 ? k / n : 0) * (D.viridis.length - 1))];

  // Axes around the canvas, in world units (m), and a scale bar: an SVG beside the canvas,
  // so that its ticks are elements a test can read.
  function niceStep(span, count) {
    const raw = span / count, mag = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 2.5, 5, 10]) if (m * mag >= raw) return m * mag;
    return 10 * mag;
  }
  (function drawAxes() {
    const ns = "http://www.w3.org/2000/svg", svg = document.getElementById("axes");
    const ox = 56 + 1, oy = 8 + 1;  // #plot's padding and the canvas's border
    svg.setAttribute("width", String(canvas.width + ox + 16));
    svg.setAttribute("height", String(canvas.height + oy + 44));
    const add = (tag, attrs, text) => {
      const e = document.createElementNS(ns, tag);
      for (const k in attrs) e.setAttribute(k, String(attrs[k]));
      if (text !== undefined) e.textContent = text;
      svg.appendChild(e);
      return e;
    };
    const label = (v) => String(Math.round(v * 1000) / 1000);
    const sx = niceStep(W, 6), sy = niceStep(H, 6);
    for (let v = Math.ceil(D.world.min[0] / sx - 1e-9) * sx; v <= D.world.max[0] + 1e-9 * sx; v += sx) {
      const x = ox + X(v);
      add("line", { x1: x, x2: x, y1: oy + canvas.height, y2: oy + canvas.height + 5, stroke: "#333" });
      add("text", { x: x, y: oy + canvas.height + 18, "text-anchor": "middle", class: "tick-x" }, label(v));
    }
    for (let v = Math.ceil(D.world.min[1] / sy - 1e-9) * sy; v <= D.world.max[1] + 1e-9 * sy; v += sy) {
      const y = oy + Y(v);
      add("line", { x1: ox - 5, x2: ox, y1: y, y2: y, stroke: "#333" });
      add("text", { x: ox - 8, y: y + 4, "text-anchor": "end", class: "tick-y" }, label(v));
    }
    add("text", { x: ox + canvas.width / 2, y: oy + canvas.height + 36, "text-anchor": "middle", id: "x-title" }, "x (m)");
    add("text", { transform: "translate(14 " + (oy + canvas.height / 2) + ") rotate(-90)", "text-anchor": "middle",
                  id: "y-title" }, "y (m)");
    const len = niceStep(W / 5, 1), bx = ox + 12, by = oy + canvas.height - 10;
    add("rect", { x: bx - 4, y: by - 14, width: len * scale + 8, height: 20, fill: "#fff", "fill-opacity": 0.8 });
    add("path", { d: "M" + bx + " " + by + " v4 h" + len * scale + " v-4", fill: "none", stroke: "#000",
                  "stroke-width": 1.5 });
    add("text", { x: bx + len * scale / 2, y: by - 2, "text-anchor": "middle", id: "scale-bar" }, label(len) + " m");
  })();

  // Static geometry (walls, occupied cells, polygons), drawn first each frame.
  function drawStatics() {
    const S = D.statics;
    if (!S) return;
    ctx.fillStyle = C.static;
    for (const [y, x0, x1] of S.rows) {
      const wx = S.origin[0] + x0 * S.res, wy = S.origin[1] + (y + 1) * S.res;
      ctx.fillRect(X(wx), Y(wy), (x1 - x0) * S.res * scale + 0.5, S.res * scale + 0.5);
    }
    for (const p of S.polygons) {
      ctx.beginPath();
      ctx.moveTo(X(p[0]), Y(p[1]));
      for (let i = 2; i < p.length; i += 2) ctx.lineTo(X(p[i]), Y(p[i + 1]));
      ctx.closePath(); ctx.fill();
    }
  }
  const mapKey = document.getElementById("map-key");

  // Cost maps: decoded once into small canvases, drawn scaled.
  const heatStops = [[255,255,255],[255,237,140],[252,140,61],[204,26,26],[64,0,13]];
  function heat(s) {
    const x = s * (heatStops.length - 1), i = Math.min(Math.floor(x), heatStops.length - 2), f = x - i;
    return heatStops[i].map((a, c) => Math.round(a + (heatStops[i + 1][c] - a) * f));
  }
  const mapImages = D.maps.map((m) => {
    const bytes = atob(m.data), c = document.createElement("canvas");
    c.width = m.size; c.height = m.size;
    const g = c.getContext("2d"), img = g.createImageData(m.size, m.size);
    for (let y = 0; y < m.size; y++) for (let x = 0; x < m.size; x++) {
      const v = bytes.charCodeAt(y * m.size + x) / 255, rgb = heat(v), k = ((m.size - 1 - y) * m.size + x) * 4;
      img.data[k] = rgb[0]; img.data[k + 1] = rgb[1]; img.data[k + 2] = rgb[2]; img.data[k + 3] = 215;
    }
    g.putImageData(img, 0, 0);
    return c;
  });
  function mapFor(frame) {
    let best = -1;
    for (let i = 0; i < D.maps.length; i++) if (D.maps[i].step <= frame) best = i;
    return best;
  }

  let cur = 0, timer = null;
  const drawn = { arrows: 0, belief: 0 };  // what the last frame drew, for tests
  function circle(x, y, r) { ctx.beginPath(); ctx.arc(X(x), Y(y), r, 0, 2 * Math.PI); }
  // Step k's commanded velocity in the world: (vx, vy), or a unicycle's v along its chord
  // over the step (the heading turned by half the step's turn), as the SVG picture's.
  function commandVelocity(k) {
    const c = D.command[k];
    if (D.model !== "unicycle") return [c[0], c[1]];
    const a = D.heading[k] + 0.5 * c[1] * D.dt;
    return [c[0] * Math.cos(a), c[0] * Math.sin(a)];
  }
  // An arrow from world point p along velocity v, one second of it (D.arrowSeconds).
  function arrow(p, v, width) {
    const x0 = X(p[0]), y0 = Y(p[1]), x1 = X(p[0] + D.arrowSeconds * v[0]), y1 = Y(p[1] + D.arrowSeconds * v[1]);
    const len = Math.hypot(x1 - x0, y1 - y0);
    if (len === 0) return;
    const ux = (x1 - x0) / len, uy = (y1 - y0) / len, head = Math.min(len, 3 + 2.5 * width);
    ctx.lineWidth = width; ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1 - ux * head * 0.5, y1 - uy * head * 0.5); ctx.stroke();
    ctx.beginPath(); ctx.moveTo(x1, y1);
    ctx.lineTo(x1 - ux * head - uy * head * 0.5, y1 - uy * head + ux * head * 0.5);
    ctx.lineTo(x1 - ux * head + uy * head * 0.5, y1 - uy * head - ux * head * 0.5);
    ctx.closePath(); ctx.fill();
    drawn.arrows++;
  }
  function draw() {
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    drawStatics();
    const step = Math.min(cur, n - 1);
    mapKey.hidden = !(showMap.checked && !showMap.disabled);
    if (showMap.checked && !showMap.disabled) {
      const i = mapFor(cur);
      document.getElementById("map-max").textContent = i >= 0 ? String(D.maps[i].max) + " (step " + D.maps[i].step + ")" : "no map yet";
      if (i >= 0) {
        const m = D.maps[i], half = m.res / 2;
        ctx.imageSmoothingEnabled = false;
        ctx.drawImage(mapImages[i], X(m.origin[0] - half), Y(m.origin[1] + (m.size - 1) * m.res + half),
                      m.size * m.res * scale, m.size * m.res * scale);
      }
    }
    // Obstacles at this frame; those the robot saw at this step in red.
    const pos = D.obstacles.pos[cur], seen = new Set(n > 0 ? D.visible[step] : []);
    for (let i = 0; i < D.obstacles.r.length; i++) {
      const x = pos[2 * i], y = pos[2 * i + 1];
      if (x === null) continue;
      circle(x, y, Math.max(1.5, D.obstacles.r[i] * scale));
      const s = seen.has(D.obstacles.id[i]);
      ctx.globalAlpha = 0.55; ctx.fillStyle = s ? C.obstacleSeen : C.obstacle; ctx.fill();
      ctx.globalAlpha = 1; ctx.strokeStyle = s ? C.obstacleSeen : C.obstacle; ctx.lineWidth = 0.8; ctx.stroke();
    }
    // Robot path so far, each step in its time's colour.
    ctx.lineWidth = 2.6; ctx.lineCap = "round";
    for (let k = 1; k <= cur; k++) {
      ctx.strokeStyle = timeColour(k - 1); ctx.beginPath();
      ctx.moveTo(X(D.robot[k - 1][0]), Y(D.robot[k - 1][1])); ctx.lineTo(X(D.robot[k][0]), Y(D.robot[k][1]));
      ctx.stroke();
    }
    // The commanded velocity along the path so far, at the SVG picture's steps.
    drawn.arrows = 0;
    ctx.strokeStyle = C.command; ctx.fillStyle = C.command;
    for (const k of D.arrows) { if (k >= cur) break; arrow(D.robot[k], commandVelocity(k), 1.2); }
    // What the planner believed at this step (noisy sensing, tracks): each obstacle as it
    // was told of it, dashed, with its estimated velocity over a second.
    drawn.belief = 0;
    if (showBelief && showBelief.checked && cur < n) {
      const b = D.belief[cur];
      ctx.strokeStyle = C.belief; ctx.fillStyle = C.belief;
      for (let i = 0; i < b.length; i += 5) {
        circle(b[i], b[i + 1], Math.max(1.5, b[i + 2] * scale));
        ctx.lineWidth = 1.4; ctx.setLineDash([4, 3]); ctx.stroke(); ctx.setLineDash([]);
        arrow([b[i], b[i + 1]], [b[i + 3], b[i + 4]], 1);
        drawn.belief++;
      }
    }
    ctx.strokeStyle = C.contact; ctx.lineWidth = 1.6;
    for (let k = 0; k < cur && k < n; k++) if (D.contact[k]) { circle(D.robot[k + 1][0], D.robot[k + 1][1], 6); ctx.stroke(); }
    const r = D.robot[cur];
    if (showPlan.checked && cur < n && D.plan[cur].length > 0) {
      const p = D.plan[cur];
      ctx.strokeStyle = C.plan; ctx.lineWidth = 2; ctx.setLineDash([6, 4]); ctx.beginPath();
      ctx.moveTo(X(p[0]), Y(p[1]));
      for (let i = 2; i < p.length; i += 2) ctx.lineTo(X(p[i]), Y(p[i + 1]));
      ctx.stroke(); ctx.setLineDash([]);
    }
    if (showSensor.checked) {
      circle(r[0], r[1], D.sensor * scale);
      ctx.strokeStyle = C.sensor; ctx.lineWidth = 1; ctx.setLineDash([3, 3]); ctx.stroke(); ctx.setLineDash([]);
    }
    circle(D.start[0], D.start[1], 6); ctx.fillStyle = C.start; ctx.fill();
    circle(D.goal[0], D.goal[1], Math.max(6, D.tol * scale)); ctx.fillStyle = C.goal; ctx.fill();
    circle(r[0], r[1], Math.max(4, D.robotRadius * scale)); ctx.fillStyle = timeColour(cur); ctx.fill();
    ctx.strokeStyle = "#000"; ctx.lineWidth = 1; ctx.stroke();
    // The heading (a wedge) and this step's commanded velocity (an arrow over a second).
    const h = D.heading[cur], size = Math.max(9, 1.8 * D.robotRadius * scale);
    const ux = Math.cos(h), uy = -Math.sin(h);
    ctx.beginPath(); ctx.moveTo(X(r[0]) + ux * size, Y(r[1]) + uy * size);
    ctx.lineTo(X(r[0]) - ux * 0.35 * size - uy * 0.45 * size, Y(r[1]) - uy * 0.35 * size + ux * 0.45 * size);
    ctx.lineTo(X(r[0]) - ux * 0.35 * size + uy * 0.45 * size, Y(r[1]) - uy * 0.35 * size - ux * 0.45 * size);
    ctx.closePath(); ctx.fillStyle = C.heading; ctx.fill();
    let command = "";
    if (cur < n) {
      const c = D.command[cur];
      ctx.strokeStyle = C.command; ctx.fillStyle = C.command;
      arrow(r, commandVelocity(cur), 2);
      command = D.model === "unicycle" ? ", command v " + c[0].toFixed(2) + " w " + c[1].toFixed(2)
                                       : ", command (" + c[0].toFixed(2) + ", " + c[1].toFixed(2) + ")";
    }
    status.textContent = "step " + cur + " / " + n + ", t = " + (cur * D.dt).toFixed(2) + " s, robot (" +
      r[0].toFixed(2) + ", " + r[1].toFixed(2) + "), heading " + h.toFixed(2) + command +
      (cur > 0 && D.contact[cur - 1] ? ", contact" : "");
    slider.value = String(cur);
    document.body.dataset.frame = String(cur);
  }
  function show(k) { cur = Math.max(0, Math.min(n, k)); draw(); }
  function pause() { if (timer !== null) { clearInterval(timer); timer = null; } }
  function play() {
    pause();
    if (cur >= n) show(0);
    timer = setInterval(() => { if (cur >= n) { pause(); return; } show(cur + 1); },
                        1000 / Number(document.getElementById("speed").value));
  }
  document.getElementById("play").addEventListener("click", play);
  document.getElementById("pause").addEventListener("click", pause);
  document.getElementById("step").addEventListener("click", () => { pause(); show(cur + 1); });
  document.getElementById("back").addEventListener("click", () => { pause(); show(cur - 1); });
  document.getElementById("speed").addEventListener("change", () => { if (timer !== null) play(); });
  slider.addEventListener("input", () => { pause(); show(Number(slider.value)); });
  for (const c of [showPlan, showSensor, showMap, showBelief]) if (c) c.addEventListener("change", draw);
  document.addEventListener("keydown", (e) => {
    if (e.key === " ") { e.preventDefault(); if (timer === null) play(); else pause(); }
    else if (e.key === "ArrowRight") { pause(); show(cur + 1); }
    else if (e.key === "ArrowLeft") { pause(); show(cur - 1); }
  });
  window.gaplanReplay = { frames: n + 1, frame: () => cur, robot: () => D.robot[cur].slice(), show: show,
                          heading: () => D.heading[cur], command: () => (cur < n ? D.command[cur].slice() : null),
                          model: D.model, arrowSteps: () => D.arrows.slice(), drawn: () => ({ ...drawn }),
                          hasBelief: showBelief !== null,
                          colours: C, hasStatics: D.statics !== null };
  draw();
})();
</script>
</body>
</html>
)HTML";

}  // namespace

namespace {

// The run's page data, a JS object in pieces: each appends its keys to d.

// The title and summary, the world, the robot's frames (position, heading), its command
// per step, the steps that draw a command arrow, and the steps in contact.
void appendRun(std::string& d, const Scenario& s, const Recording& rec, const RunResult& r,
               std::string_view title) {
  const int n = static_cast<int>(rec.steps.size());
  d += fmt::format("\"title\":{},", jsString(title));
  d += fmt::format(
      "\"summary\":{},",
      jsString(fmt::format(
          "planner {}, seed {}: {} in {} steps, path {:.2f} m, {} contact episodes, "
          "{} obstacles",
          s.planner.name, s.planner.seed, r.reached ? "reached the goal" : "did not reach the goal",
          r.steps, r.path_length, r.collisions, s.obstacles.size())));
  d += fmt::format("\"world\":{{\"min\":{},\"max\":{}}},", point(s.world.bounds.min),
                   point(s.world.bounds.max));
  d += fmt::format(
      "\"dt\":{},\"robotRadius\":{},\"sensor\":{},\"tol\":{},\"start\":{},\"goal\":{},\n",
      num(s.time_step, 6), num(s.robot.radius, 4), num(s.robot.sensor_range, 4),
      num(s.goalTolerance(), 4), point(s.robot.start), point(s.robot.goal));
  // Robot: frame k is the start of step k; the last frame is where it ended.
  d += "\"robot\":[";
  for (int k = 0; k < n; ++k) d += point(rec.steps[k].robot) + ",";
  d += point(n > 0 ? rec.steps.back().next : s.robot.start) + "],\n";
  // The heading per frame and the command per step: (vx, vy) or (v, w).
  const bool unicycle = s.robot.model == RobotModel::kUnicycle;
  d += fmt::format("\"model\":\"{}\",\"heading\":[", unicycle ? "unicycle" : "holonomic");
  for (int k = 0; k < n; ++k) d += num(rec.steps[k].heading, 4) + ",";
  d += num(n > 0 ? rec.steps.back().next_heading : s.robot.startHeading(), 4) + "],\n\"command\":[";
  for (int k = 0; k < n; ++k) {
    const VelocityCommand& c = rec.steps[k].command;
    d += fmt::format("{}[{},{}]", k ? "," : "", num(unicycle ? c.v : c.velocity.x, 4),
                     num(unicycle ? c.w : c.velocity.y, 4));
  }
  d += "],\n\"arrowSeconds\":" + num(arrows::kSeconds, 3) + ",\"arrows\":[";
  const std::vector<int> arrow_steps = arrows::commandSteps(s, rec);
  for (std::size_t i = 0; i < arrow_steps.size(); ++i)
    d += fmt::format("{}{}", i ? "," : "", arrow_steps[i]);
  d += "],\n\"contact\":[";
  for (int k = 0; k < n; ++k) d += fmt::format("{}{}", k ? "," : "", rec.steps[k].contact ? 1 : 0);
  d += "],\n";
}

// Per step, the plan's points and the ids of the obstacles visible (into ever_seen too).
void appendPlansAndVisible(std::string& d, const Recording& rec,
                           std::unordered_set<std::int64_t>& ever_seen) {
  const int n = static_cast<int>(rec.steps.size());
  d += "\"plan\":[";
  for (int k = 0; k < n; ++k) {
    d += k ? ",[" : "[";
    const auto& p = rec.steps[k].plan;
    for (std::size_t i = 0; i < p.size(); ++i)
      d += fmt::format("{}{},{}", i ? "," : "", num(p[i].x, 3), num(p[i].y, 3));
    d += "]";
  }
  d += "],\n\"visible\":[";
  for (int k = 0; k < n; ++k) {
    d += k ? ",[" : "[";
    const auto& v = rec.steps[k].visible;
    for (std::size_t i = 0; i < v.size(); ++i) {
      d += fmt::format("{}{}", i ? "," : "", v[i]);
      ever_seen.insert(v[i]);
    }
    d += "]";
  }
  d += "],\n";
}

// Whether the recorder kept what the planner believed; if so, appended per step.
bool appendBelief(std::string& d, const Recording& rec) {
  const int n = static_cast<int>(rec.steps.size());
  // What the planner believed, per step as [x, y, radius, vx, vy] per obstacle: only when
  // the recorder kept it (some estimate was uncertain), so exact runs carry none.
  const bool believed = std::any_of(rec.steps.begin(), rec.steps.end(),
                                    [](const RecordedStep& st) { return !st.believed.empty(); });
  if (believed) {
    d += "\"belief\":[";
    for (int k = 0; k < n; ++k) {
      d += k ? ",[" : "[";
      const auto& b = rec.steps[k].believed;
      for (std::size_t i = 0; i < b.size(); ++i)
        d += fmt::format("{}{},{},{},{},{}", i ? "," : "", num(b[i].position.x, 3),
                         num(b[i].position.y, 3), num(b[i].radius, 3), num(b[i].velocity.x, 3),
                         num(b[i].velocity.y, 3));
      d += "]\n";
    }
    d += "],\n";
  }
  return believed;
}

// The obstacles shown (every one, or those ever seen when all would be too many): ids,
// radii and each frame's positions.
void appendObstacles(std::string& d, const Scenario& s, int n,
                     const std::unordered_set<std::int64_t>& ever_seen) {
  std::vector<const Obstacle*> shown;
  const bool all = static_cast<long long>(s.obstacles.size()) * (n + 1) <= kMaxObstaclePositions;
  for (const auto& o : s.obstacles)
    if (all || ever_seen.count(o.id)) shown.push_back(&o);
  d += "\"obstacles\":{\"id\":[";
  for (std::size_t i = 0; i < shown.size(); ++i)
    d += fmt::format("{}{}", i ? "," : "", shown[i]->id);
  d += "],\"r\":[";
  for (std::size_t i = 0; i < shown.size(); ++i)
    d += fmt::format("{}{}", i ? "," : "", num(shown[i]->radius, 3));
  d += "],\"pos\":[\n";
  for (int k = 0; k <= n; ++k) {
    d += k ? ",[" : "[";
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const auto st = stateAt(*shown[i], s.world, k * s.time_step);
      if (i) d += ',';
      d += st ? fmt::format("{},{}", num(st->p.x, 2), num(st->p.y, 2)) : std::string("null,null");
    }
    d += "]\n";
  }
  d += "]},\n";
}

// The recorded cost maps, each as log-scaled bytes in base64.
void appendMaps(std::string& d, const Recording& rec) {
  d += "\"maps\":[";
  bool first = true;
  for (const MapSnapshot& m : rec.maps) {
    float hi = 0;
    for (const float c : m.cost) hi = std::max(hi, c);
    std::vector<unsigned char> bytes(m.cost.size());
    for (std::size_t i = 0; i < m.cost.size(); ++i) {
      const double v = hi > 0 ? std::log1p(std::max(0.0f, m.cost[i])) / std::log1p(hi) : 0.0;
      bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
    }
    d += fmt::format(
        "{}{{\"step\":{},\"size\":{},\"res\":{},\"origin\":{},\"max\":{},\"data\":\"{}\"}}\n",
        first ? "" : ",", m.step, m.size, num(m.resolution, 6), point(m.origin), num(hi, 3),
        base64(bytes));
    first = false;
  }
  d += "],\n";
}

// The named colours, the time scale and the static geometry; closes the object.
void appendColoursAndStatics(std::string& d, const Scenario& s) {
  d += "\"colours\":{";
  for (std::size_t i = 0; i < palette::kNamed.size(); ++i)
    d += fmt::format("{}\"{}\":\"{}\"", i ? "," : "", palette::kNamed[i].first,
                     palette::kNamed[i].second);
  d += "},\"viridis\":[";
  constexpr int kTimeColours = 64;
  for (int i = 0; i < kTimeColours; ++i)
    d += fmt::format("{}\"{}\"", i ? "," : "", svg::viridis(i / (kTimeColours - 1.0)));
  d += "],\n\"statics\":" + staticsJson(s.world) + "}";
}

// The page with its keys filled in, the data last.
std::string fillPage(const std::string& d, const Scenario& s, bool believed,
                     std::string_view title) {
  std::string page = kPage;
  const auto put = [&page](std::string_view key, std::string_view value) {
    for (auto at = page.find(key); at != std::string::npos; at = page.find(key, at + value.size()))
      page.replace(at, key.size(), value);
  };
  for (const auto& [name, colour] : palette::kNamed) put(fmt::format("@C_{}@", name), colour);
  put("@HEAT_STOPS@", gradientStops(svg::heat));
  put("@VIRIDIS_STOPS@", gradientStops(svg::viridis));
  put("@ARROW_EVERY@", std::to_string(arrows::stride(s)));
  put("@ARROW_SECONDS@", num(arrows::kSeconds, 3));
  put("@BELIEF_TOGGLE@",
      believed ? "<label><input id=\"show-belief\" type=\"checkbox\" checked> what the planner "
                 "believed</label>"
               : "");
  put("@BELIEF_LEGEND@",
      believed ? fmt::format("<span><i class=\"sw\" style=\"border:2px dashed {};box-sizing:"
                             "border-box\"></i>obstacle as the planner believed it (its estimate, "
                             "velocity x {} s)</span>",
                             palette::kBelief, num(arrows::kSeconds, 3))
               : std::string());
  put("@STATIC_LEGEND@",
      s.world.hasStatics() ? fmt::format("<span><i class=\"sw\" style=\"background:{}\"></i>wall / "
                                         "static map</span>",
                                         palette::kStatic)
                           : std::string());
  // The title and the data last, the later in the page first: either may hold any key above.
  const auto t = page.find("@TITLE@"), p = page.find("@DATA@");
  page.replace(p, 6, d);
  page.replace(t, 7, svg::escape(title));
  return page;
}

}  // namespace

std::string replayHtml(const Scenario& s, const Recording& rec, const RunResult& r,
                       std::string_view title) {
  std::string d = "{";
  appendRun(d, s, rec, r, title);
  std::unordered_set<std::int64_t> ever_seen;
  appendPlansAndVisible(d, rec, ever_seen);
  const bool believed = appendBelief(d, rec);
  appendObstacles(d, s, static_cast<int>(rec.steps.size()), ever_seen);
  appendMaps(d, rec);
  appendColoursAndStatics(d, s);
  return fillPage(d, s, believed, title);
}

}  // namespace gaplan
