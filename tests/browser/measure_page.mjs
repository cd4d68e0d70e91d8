// Measures a mission page in headless Chromium (not a test; docs/viewer.md, "Size", records its numbers):
// the time from opening the file to the page being ready, and the mean time of one slider move (every
// marker and travelled path placed again) over 50 moves across the mission; optionally a screenshot.
//   node tests/browser/measure_page.mjs PAGE.html [SCREENSHOT.png]
import { resolve } from "node:path";
import { pathToFileURL } from "node:url";
import { chromium } from "playwright-core";

const [file, shot] = process.argv.slice(2);
if (!file) {
  console.error("usage: node measure_page.mjs PAGE.html [SCREENSHOT.png]");
  process.exit(2);
}
const browser = await chromium.launch({executablePath: process.env.RESCUEPLAN_CHROMIUM || "/usr/bin/chromium",
                                       headless: true, args: ["--no-sandbox", "--disable-gpu"]});
const page = await browser.newPage({viewport: {width: 1400, height: 900}});
const errors = [];
page.on("pageerror", (e) => errors.push(e.message));
page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
const started = Date.now();
await page.goto(pathToFileURL(resolve(file)).href);
await page.waitForFunction(() => window.rescueplanViewer && window.rescueplanViewer.ready, null, {timeout: 120000});
const loadMs = Date.now() - started;
const moveMs = await page.evaluate(() => {
  const slider = document.getElementById("time-slider"), end = window.rescueplanViewer.endS;
  const t0 = performance.now();
  for (let i = 1; i <= 50; ++i) {
    slider.value = String((end * i) / 51);
    slider.dispatchEvent(new Event("input"));
  }
  return (performance.now() - t0) / 50;
});
if (shot) await page.screenshot({path: shot});
console.log(JSON.stringify({page: file, load_ms: loadMs, slider_move_ms: Number(moveMs.toFixed(2)), errors}));
await browser.close();
process.exit(errors.length ? 1 : 0);
