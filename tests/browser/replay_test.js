// Opens a gaplan replay page (gaplan run --html) in headless chromium, clicks
// play, and checks that the robot moves, the toggles work, the command arrows are
// the tenth steps', nothing is fetched and nothing logs an error. NOISY, a page of a
// run with noisy sensing, is checked for its layer of what the planner believed.
// Usage: node replay_test.js PAGE.html [NOISY.html]
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { chromium } = require("playwright-core");

// A noisy run's page: the toggle shows and hides the obstacles as the planner believed them.
async function checkBelief(context, noisy_path, problems) {
  const page = await context.newPage();
  page.on("pageerror", (e) => problems.push("page error: " + e.message));
  await page.goto("file://" + noisy_path);
  await page.waitForFunction(() => window.gaplanReplay !== undefined, null, { timeout: 10000 });
  if (!(await page.evaluate(() => window.gaplanReplay.hasBelief))) throw new Error("a noisy run's page has no belief layer");
  if (!(await page.isChecked("#show-belief"))) throw new Error("the belief layer is off at first");
  const frame = await page.evaluate(() => {
    const g = window.gaplanReplay;
    for (let k = 0; k < g.frames - 1; k++) { g.show(k); if (g.drawn().belief > 0) return k; }
    return -1;
  });
  if (frame < 0) throw new Error("no frame of the noisy run draws a believed obstacle");
  await page.click("#show-belief");
  if ((await page.evaluate(() => window.gaplanReplay.drawn().belief)) !== 0) throw new Error("the belief toggle did not hide it");
  await page.click("#show-belief");
  if ((await page.evaluate(() => window.gaplanReplay.drawn().belief)) === 0) throw new Error("the belief toggle did not show it again");
  if (problems.length) throw new Error(problems.join("\n"));
  console.log("ok: noisy page shows the planner's beliefs from frame " + frame + ", toggled off and on");
  await page.close();
}

async function main() {
  const page_path = path.resolve(process.argv[2] || "");
  if (!fs.existsSync(page_path)) throw new Error("no such page: " + page_path);
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "gaplan-chromium-"));
  const problems = [];
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  try {
    const page = context.pages()[0] || (await context.newPage());
    page.on("console", (m) => { if (m.type() === "error" || m.type() === "warning") problems.push("console " + m.type() + ": " + m.text()); });
    page.on("pageerror", (e) => problems.push("page error: " + e.message));
    page.on("request", (r) => { if (!r.url().startsWith("file:") && !r.url().startsWith("data:")) problems.push("fetched " + r.url()); });
    await page.goto("file://" + page_path);
    await page.waitForFunction(() => window.gaplanReplay !== undefined, null, { timeout: 10000 });
    const frames = await page.evaluate(() => window.gaplanReplay.frames);
    if (frames < 3) throw new Error("the run has only " + frames + " frames");
    const before = await page.evaluate(() => window.gaplanReplay.robot());

    // Axes in metres around the canvas, and a scale bar: SVG elements beside it.
    const axes = await page.evaluate(() => ({
      x: [...document.querySelectorAll("#axes .tick-x")].map((e) => e.textContent),
      y: [...document.querySelectorAll("#axes .tick-y")].map((e) => e.textContent),
      xTitle: document.getElementById("x-title").textContent,
      yTitle: document.getElementById("y-title").textContent,
      bar: document.getElementById("scale-bar").textContent,
    }));
    if (axes.x.length < 3 || axes.y.length < 3) throw new Error("too few axis ticks: " + JSON.stringify(axes));
    if (axes.x[0] !== "0" || axes.x[axes.x.length - 1] !== "100") throw new Error("x ticks do not span the 100 m world: " + axes.x);
    if (axes.xTitle !== "x (m)" || axes.yTitle !== "y (m)") throw new Error("axis titles: " + JSON.stringify(axes));
    if (axes.bar !== "20 m") throw new Error("scale bar: " + axes.bar);
    // The legend's swatches are the colours the canvas draws with (one palette with the SVG).
    const swatches = await page.evaluate(() => {
      const c = window.gaplanReplay.colours, sw = [...document.querySelectorAll("#legend .sw")];
      const css = (hex) => { const d = document.createElement("i"); d.style.background = hex; document.body.appendChild(d);
                             const v = getComputedStyle(d).backgroundColor; d.remove(); return v; };
      return { start: [getComputedStyle(sw[0]).backgroundColor, css(c.start)], goal: [getComputedStyle(sw[1]).backgroundColor, css(c.goal)] };
    });
    for (const k of ["start", "goal"]) if (swatches[k][0] !== swatches[k][1]) throw new Error(k + " swatch " + swatches[k][0] + " is not the canvas's " + swatches[k][1]);
    // The cost-map key shows only with the cost map.
    if (!(await page.isHidden("#map-key"))) throw new Error("the cost-map key shows without the cost map");

    await page.selectOption("#speed", "120");
    await page.click("#play");
    await page.waitForFunction(() => window.gaplanReplay.frame() >= 3, null, { timeout: 10000 });
    await page.click("#pause");
    const paused = await page.evaluate(() => window.gaplanReplay.frame());
    await page.waitForTimeout(200);
    if ((await page.evaluate(() => window.gaplanReplay.frame())) !== paused) throw new Error("pause did not stop the replay");
    const after = await page.evaluate(() => window.gaplanReplay.robot());
    if (after[0] === before[0] && after[1] === before[1]) throw new Error("the robot did not move: " + JSON.stringify(after));
    // The heading and the step's command are drawn and named in the status line.
    const hc = await page.evaluate(() => [window.gaplanReplay.heading(), window.gaplanReplay.command(), window.gaplanReplay.model]);
    if (typeof hc[0] !== "number" || !Number.isFinite(hc[0])) throw new Error("no heading: " + JSON.stringify(hc));
    if (!Array.isArray(hc[1]) || hc[1].length !== 2) throw new Error("no command: " + JSON.stringify(hc));
    if (hc[2] !== "holonomic" && hc[2] !== "unicycle") throw new Error("no robot model: " + JSON.stringify(hc));
    if (!/heading -?\d/.test(await page.textContent("#status")) || !/command/.test(await page.textContent("#status")))
      throw new Error("the status names no heading or command: " + (await page.textContent("#status")));

    await page.click("#step");
    if ((await page.evaluate(() => window.gaplanReplay.frame())) !== paused + 1) throw new Error("step did not advance one frame");
    await page.fill("#time", "0");
    await page.dispatchEvent("#time", "input");
    if ((await page.evaluate(() => window.gaplanReplay.frame())) !== 0) throw new Error("the slider did not move the replay");
    const status = await page.textContent("#status");
    if (!status.startsWith("step 0 /")) throw new Error("unexpected status: " + status);
    for (const id of ["#show-plan", "#show-sensor", "#show-map"]) {
      if (await page.isEnabled(id)) await page.click(id);
    }
    if (!(await page.isEnabled("#show-map"))) throw new Error("the page has no cost maps");
    if (!(await page.isChecked("#show-map"))) throw new Error("the cost-map toggle did not toggle");
    await page.click("#step");
    if (!(await page.isVisible("#map-key"))) throw new Error("the cost-map key is hidden with the cost map on");
    const key = await page.textContent("#map-key");
    if (!/log scale/.test(key) || !/\(step \d+\)/.test(key)) throw new Error("cost-map key: " + key);
    // Exact sensing: no layer of beliefs, no toggle. The command arrows along the path: every
    // tenth step (table1's steps are 1 s, so ten of them hold an arrow of a second) and where
    // it changed sharply; at the last frame each one with a command drawn, and no live arrow.
    if (await page.evaluate(() => window.gaplanReplay.hasBelief) || (await page.$("#show-belief")) !== null)
      throw new Error("an exact run's page has a belief layer");
    const arrows = await page.evaluate(() => {
      const g = window.gaplanReplay, steps = g.arrowSteps();
      const moving = steps.filter((k) => { g.show(k); const c = g.command(); return c[0] !== 0 || c[1] !== 0; }).length;
      g.show(g.frames - 1);
      return { steps, moving, drawn: g.drawn().arrows, frames: g.frames };
    });
    const tenth = arrows.steps.filter((k) => k % 10 === 0).length;
    if (tenth !== Math.ceil((arrows.frames - 1) / 10)) throw new Error("arrows not at every tenth step: " + JSON.stringify(arrows));
    if (arrows.drawn !== arrows.moving) throw new Error("the last frame draws " + arrows.drawn + " arrows, not " + arrows.moving);
    await page.waitForTimeout(100);
    if (problems.length) throw new Error(problems.join("\n"));
    if (process.argv[3]) await checkBelief(context, path.resolve(process.argv[3]), problems);
    console.log("ok: replay page played " + paused + " of " + frames + " frames; robot moved from " +
                JSON.stringify(before) + " to " + JSON.stringify(after));
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}

main().catch((e) => { console.error("FAIL: " + (e && e.stack ? e.stack : e)); process.exit(1); });
