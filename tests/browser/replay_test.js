// Opens a gaplan replay page (gaplan run --html) in headless chromium, clicks
// play, and checks that the robot moves, the toggles work, nothing is fetched
// and nothing logs an error. Usage: node replay_test.js PAGE.html
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { chromium } = require("playwright-core");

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

    await page.selectOption("#speed", "120");
    await page.click("#play");
    await page.waitForFunction(() => window.gaplanReplay.frame() >= 3, null, { timeout: 10000 });
    await page.click("#pause");
    const paused = await page.evaluate(() => window.gaplanReplay.frame());
    await page.waitForTimeout(200);
    if ((await page.evaluate(() => window.gaplanReplay.frame())) !== paused) throw new Error("pause did not stop the replay");
    const after = await page.evaluate(() => window.gaplanReplay.robot());
    if (after[0] === before[0] && after[1] === before[1]) throw new Error("the robot did not move: " + JSON.stringify(after));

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
    await page.waitForTimeout(100);
    if (problems.length) throw new Error(problems.join("\n"));
    console.log("ok: replay page played " + paused + " of " + frames + " frames; robot moved from " +
                JSON.stringify(before) + " to " + JSON.stringify(after));
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
}

main().catch((e) => { console.error("FAIL: " + (e && e.stack ? e.stack : e)); process.exit(1); });
