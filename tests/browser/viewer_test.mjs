// The mission page (`rescueplan view`, docs/viewer.md) in a real browser: headless Chromium driven by
// playwright-core. For each fixture plan it writes the page, opens it from a file and checks that it loads
// without console or page errors and without any request, draws one path per route, puts every vehicle
// marker where the plan says at several times (within 1 px; the positions are computed here from the plan
// and scenario files, not taken from the page), shows a task's arrival on hover, hides and shows a vehicle,
// moves the timeline's cursor with the slider, plays, and writes a screenshot.
//   node viewer_test.mjs --rescueplan BIN --data tests/data/viewer --out build/viewer-test
// Exits 1 on the first failed check, with what was expected and what was found. A missing browser or
// playwright-core is a failure too (scripts/install-deps installs both).
import { execFileSync } from "node:child_process";
import { existsSync, mkdirSync, readFileSync } from "node:fs";
import { join, resolve } from "node:path";
import { pathToFileURL } from "node:url";

const args = Object.fromEntries(process.argv.slice(2).reduce((pairs, a, i, all) =>
  (a.startsWith("--") ? [...pairs, [a.slice(2), all[i + 1]]] : pairs), []));
for (const required of ["rescueplan", "data", "out"])
  if (!args[required]) fail(`missing --${required}`);
const chromium = process.env.RESCUEPLAN_CHROMIUM || "/usr/bin/chromium";
const fixtures = [
  {name: "cruise-speed", scenario: "mission.json", plan: "plan-speed.json"},
  {name: "speed-profile", scenario: "mission.json", plan: "plan-times.json"},
  // The same plan against deadlines it misses (T2, T14): marked late on the map and in the tooltip.
  {name: "late-tasks", scenario: "mission-late.json", plan: "plan-speed.json"},
  // No routes at all (an infeasible plan): the page still loads, every task shown unserved.
  {name: "no-routes", scenario: "mission.json", plan: "plan-empty.json"},
];
const tolerancePx = 1;

function fail(message) {
  console.error(`FAIL: ${message}`);
  process.exit(1);
}
function check(condition, message) {
  if (!condition) fail(message);
}

let playwright;
try {
  playwright = await import("playwright-core");
} catch (e) {
  fail(`playwright-core is not installed in tests/browser/node_modules (run scripts/install-deps): ${e.message}`);
}
check(existsSync(chromium), `no browser at ${chromium} (run scripts/install-deps, which installs Debian's chromium)`);

// ---- the plan's own timing, from the files (docs/formats.md, "Timing") ---------------------------------
const near = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]) <= 1e-3;

// Timed samples [x, y, t] of a route: its `times` where it has them; otherwise cruise speed along the path,
// standing at each task for its service time and at the base between two sorties for the turnaround.
function expectedTrack(scenario, route) {
  if (route.times) return route.path.map((p, i) => [p[0], p[1], route.times[i]]);
  const vehicleType = scenario.vehicle_types.find((v) => route.vehicle.startsWith(`${v.name}-`) &&
                                                        /^\d+$/.test(route.vehicle.slice(v.name.length + 1)));
  const task = (id) => scenario.tasks.find((t) => t.id === id);
  const sorties = route.sorties || [route.tasks];
  const stops = [];  // in order: [position, dwell]
  sorties.forEach((sortie, k) => {
    if (k > 0) stops.push([scenario.base, vehicleType.turnaround || 0]);
    for (const id of sortie) stops.push([task(id).position, task(id).service_time || 0]);
  });
  const samples = [];
  let t = 0, next = 0;
  route.path.forEach((p, i) => {
    if (i > 0) t += Math.hypot(p[0] - route.path[i - 1][0], p[1] - route.path[i - 1][1]) / vehicleType.speed;
    samples.push([p[0], p[1], t]);
    while (next < stops.length && near(p, stops[next][0])) {
      t += stops[next][1];
      samples.push([p[0], p[1], t]);
      ++next;
    }
  });
  check(next === stops.length, `${route.vehicle}: only ${next} of ${stops.length} stops are path vertices`);
  return samples;
}

// Where the vehicle is at time t: straight between the last sample at or before t and the next one.
function positionAt(samples, t) {
  let i = 0;
  while (i + 1 < samples.length && samples[i + 1][2] <= t) ++i;
  if (i + 1 === samples.length || t <= samples[0][2]) return samples[i];
  const a = samples[i], b = samples[i + 1];
  const f = (t - a[2]) / (b[2] - a[2]);
  return [a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])];
}

// ---- the page ----------------------------------------------------------------------------------------
async function setSlider(page, t) {
  await page.evaluate((value) => {
    const slider = document.getElementById("time-slider");
    slider.value = String(value);
    slider.dispatchEvent(new Event("input", {bubbles: true}));
  }, t);
}

// The screen point of a world point, through the map's own transform (view box, aspect, y flip).
async function screenPoints(page, points) {
  return page.evaluate((pts) => {
    const m = document.getElementById("world").getScreenCTM();
    return pts.map(([x, y]) => [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]);
  }, points);
}

async function markerCentres(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll(".vehicle-marker")].map((m) => {
    const r = m.getBoundingClientRect();
    return [m.getAttribute("data-vehicle"), [r.left + r.width / 2, r.top + r.height / 2, r.width]];
  })));
}

async function testFixture(browser, fixture) {
  const outDir = resolve(args.out);
  mkdirSync(outDir, {recursive: true});
  const scenarioFile = join(args.data, fixture.scenario), planFile = join(args.data, fixture.plan);
  const htmlFile = join(outDir, `viewer-${fixture.name}.html`);
  execFileSync(args.rescueplan, ["view", scenarioFile, planFile, "--out", htmlFile], {stdio: "inherit"});
  const scenario = JSON.parse(readFileSync(scenarioFile, "utf8"));
  const plan = JSON.parse(readFileSync(planFile, "utf8"));
  const tracks = plan.routes.map((r) => expectedTrack(scenario, r));
  // The page's slider spans at least a second, also when nothing moves.
  const endS = Math.max(1, ...tracks.map((s) => s[s.length - 1][2]));

  const page = await browser.newPage({viewport: {width: 1400, height: 900}});
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  page.on("request", (r) => { if (!r.url().startsWith("file:")) problems.push(`request to ${r.url()}`); });
  await page.goto(pathToFileURL(htmlFile).href);
  await page.waitForFunction(() => window.rescueplanViewer && window.rescueplanViewer.ready, null, {timeout: 10000});
  check(problems.length === 0, `${fixture.name}: ${problems.join("; ")}`);

  const drawn = await page.locator("path.route").count();
  check(drawn === plan.routes.length, `${fixture.name}: ${drawn} route paths drawn, the plan has ${plan.routes.length}`);
  const pageEnd = await page.evaluate(() => window.rescueplanViewer.endS);
  check(Math.abs(pageEnd - endS) < 1e-2, `${fixture.name}: the slider ends at ${pageEnd} s, the plan at ${endS} s`);

  // Times across the mission, and a moment inside a dwell at a task (service time) or at the base.
  const times = [0, 0.07, 0.21, 0.38, 0.5, 0.66, 0.83, 0.97, 1].map((f) => f * endS);
  tracks.forEach((s) => { for (let i = 1; i < s.length; ++i) if (s[i][2] > s[i - 1][2] && near(s[i], s[i - 1])) times.push((s[i][2] + s[i - 1][2]) / 2); });
  const gantt = await page.evaluate(() => ({left: Number(document.getElementById("gantt").dataset.plotLeft),
                                            width: Number(document.getElementById("gantt").dataset.plotWidth)}));
  let compared = 0;
  for (const t of times.slice(0, 16)) {
    await setSlider(page, t);
    const want = await screenPoints(page, tracks.map((s) => positionAt(s, t)));
    const got = await markerCentres(page);
    plan.routes.forEach((r, k) => {
      const g = got[r.vehicle];
      check(g && g[2] > 0, `${fixture.name}: no visible marker for ${r.vehicle}`);
      const off = Math.hypot(g[0] - want[k][0], g[1] - want[k][1]);
      check(off <= tolerancePx, `${fixture.name}: t = ${t.toFixed(3)} s: ${r.vehicle} drawn at (${g[0].toFixed(2)}, ` +
            `${g[1].toFixed(2)}), the plan puts it at (${want[k][0].toFixed(2)}, ${want[k][1].toFixed(2)}): ${off.toFixed(2)} px`);
      ++compared;
    });
    const cursor = Number(await page.locator("#gantt-cursor").getAttribute("x1"));
    const wantX = gantt.left + (t / endS) * gantt.width;
    check(Math.abs(cursor - wantX) <= 0.5, `${fixture.name}: t = ${t} s: timeline cursor at x ${cursor}, expected ${wantX}`);
  }

  if (plan.routes.length === 0) {
    const unserved = await page.locator("circle.task.unserved").count();
    check(unserved === scenario.tasks.length, `${fixture.name}: ${unserved} tasks shown unserved of ${scenario.tasks.length}`);
    const box = await page.locator("circle.task").first().boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    const text = await page.locator("#tooltip").innerText();
    check(text.includes("not served"), `${fixture.name}: the tooltip of an unserved task says "${text}"`);
    check(problems.length === 0, `${fixture.name}: ${problems.join("; ")}`);
    await page.close();
    console.log(`ok ${fixture.name}: no routes, ${unserved} unserved tasks`);
    return;
  }

  // Zoomed in (the wheel over the map), the markers still sit on the plan's positions; a double click returns.
  const mapBox = await page.locator("#map").boundingBox();
  await page.mouse.move(mapBox.x + mapBox.width * 0.45, mapBox.y + mapBox.height * 0.55);
  const viewWidth = () => page.evaluate(() => document.getElementById("map").viewBox.baseVal.width);
  const homeWidth = await viewWidth();
  for (let i = 0; i < 4; ++i) await page.mouse.wheel(0, -120);
  await page.waitForTimeout(100);
  check(await viewWidth() < 0.7 * homeWidth, `${fixture.name}: the wheel did not zoom in`);
  const zoomT = 0.3 * endS;
  await setSlider(page, zoomT);
  const zoomWant = await screenPoints(page, tracks.map((s) => positionAt(s, zoomT)));
  const zoomGot = await markerCentres(page);
  plan.routes.forEach((r, k) => {
    const off = Math.hypot(zoomGot[r.vehicle][0] - zoomWant[k][0], zoomGot[r.vehicle][1] - zoomWant[k][1]);
    check(off <= tolerancePx, `${fixture.name}: zoomed in, ${r.vehicle} is ${off.toFixed(2)} px from the plan's position`);
  });
  await page.mouse.dblclick(mapBox.x + 5, mapBox.y + 5);
  check(Math.abs(await viewWidth() - homeWidth) < 1e-6 * homeWidth, `${fixture.name}: a double click did not return`);

  // Hover: the tooltip of a served task away from the base shows its arrival.
  await setSlider(page, 0);
  const servedTasks = plan.routes.flatMap((r) => r.tasks.map((id, i) => ({id, arrival: r.arrivals[i], vehicle: r.vehicle})));
  const sample = servedTasks.filter((s) => {
    const p = scenario.tasks.find((t) => t.id === s.id).position;
    return Math.hypot(p[0] - scenario.base[0], p[1] - scenario.base[1]) > 800;
  }).slice(0, 3);
  check(sample.length > 0, `${fixture.name}: no task to hover`);
  for (const s of sample) {
    const box = await page.locator(`circle.task[data-task="${s.id}"]`).boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    const tooltip = page.locator("#tooltip");
    await tooltip.waitFor({state: "visible", timeout: 3000});
    const text = await tooltip.innerText();
    const shown = /arrival ([0-9.]+) s/.exec(text);
    check(shown && Math.abs(Number(shown[1]) - s.arrival) <= 0.05 + 1e-9,
          `${fixture.name}: hovering ${s.id} shows "${text.replace(/\n/g, " | ")}", its arrival is ${s.arrival} s`);
    check(text.includes(s.id) && text.includes(s.vehicle), `${fixture.name}: the tooltip of ${s.id} lacks its id or vehicle: ${text}`);
    await page.mouse.move(2, 2);
  }

  // Late tasks: those whose arrival in the plan is after their deadline, and only those, are marked.
  const late = servedTasks.filter((s) => {
    const d = scenario.tasks.find((t) => t.id === s.id).deadline;
    return d !== undefined && s.arrival > d * (1 + 1e-9);
  }).map((s) => s.id).sort();
  const marked = (await page.locator("circle.task.late").evaluateAll((cs) => cs.map((c) => c.getAttribute("data-task")))).sort();
  check(JSON.stringify(marked) === JSON.stringify(late), `${fixture.name}: late tasks marked ${marked}, late in the plan ${late}`);
  if (fixture.name === "late-tasks") check(late.length === 2, `${fixture.name}: the fixture should have 2 late tasks, has ${late}`);
  for (const id of late) {
    const box = await page.locator(`circle.task[data-task="${id}"]`).boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    const text = await page.locator("#tooltip").innerText();
    check(/late by [0-9.]+ s/.test(text), `${fixture.name}: the tooltip of late task ${id} does not say so: ${text}`);
    await page.mouse.move(2, 2);
  }
  const verdict = await page.locator("#verdict").innerText();
  check(late.length === 0 || /violation/.test(verdict), `${fixture.name}: the header says "${verdict}" of a plan with late tasks`);

  // Hovering a vehicle's marker names it and its next task (the others hidden: near the base they overlap).
  await page.locator("#show-none").click();
  check(await page.locator(".vehicle-marker:visible").count() === 0, `${fixture.name}: "hide all" left markers`);
  await page.locator(`#vehicle-list input[data-vehicle="${plan.routes[0].vehicle}"]`).click();
  await setSlider(page, 1);
  const mbox = await page.locator(`.vehicle-marker[data-vehicle="${plan.routes[0].vehicle}"]`).boundingBox();
  await page.mouse.move(mbox.x + mbox.width / 2, mbox.y + mbox.height / 2);
  const vtext = await page.locator("#tooltip").innerText();
  check(vtext.includes(plan.routes[0].vehicle) && vtext.includes(`next: ${plan.routes[0].tasks[0]}`),
        `${fixture.name}: the tooltip of ${plan.routes[0].vehicle} at t = 1 s says "${vtext.replace(/\n/g, " | ")}"`);
  await page.mouse.move(2, 2);
  await page.locator("#show-all").click();

  // Show or hide a vehicle: its marker and path go, the others stay; back again.
  const first = plan.routes[0].vehicle;
  const marker = page.locator(`.vehicle-marker[data-vehicle="${first}"]`);
  await page.locator(`#vehicle-list input[data-vehicle="${first}"]`).click();
  check(await marker.isHidden(), `${fixture.name}: ${first}'s marker still shows after hiding it`);
  check(await page.locator(`path.route[data-vehicle="${first}"]`).isHidden(), `${fixture.name}: ${first}'s route still shows`);
  if (plan.routes.length > 1)
    check(await page.locator(`.vehicle-marker[data-vehicle="${plan.routes[1].vehicle}"]`).isVisible(),
          `${fixture.name}: hiding ${first} hid another vehicle`);
  await page.locator(`#vehicle-list input[data-vehicle="${first}"]`).click();
  check(await marker.isVisible(), `${fixture.name}: ${first}'s marker does not come back`);

  // Play moves the time on; pause stops it.
  await setSlider(page, 0);
  await page.locator("#play").click();
  await page.waitForFunction(() => window.rescueplanViewer.time() > 0, null, {timeout: 5000});
  await page.locator("#play").click();
  const paused = await page.evaluate(() => window.rescueplanViewer.time());
  await page.waitForTimeout(300);
  check(await page.evaluate(() => window.rescueplanViewer.time()) === paused, `${fixture.name}: pause did not stop the time`);

  // The screenshot for the docs: mid-mission, one task's tooltip open.
  await setSlider(page, 0.42 * endS);
  const shown = await page.locator(`circle.task[data-task="${sample[0].id}"]`).boundingBox();
  await page.mouse.move(shown.x + shown.width / 2, shown.y + shown.height / 2);
  await page.screenshot({path: join(outDir, `viewer-${fixture.name}.png`)});
  check(problems.length === 0, `${fixture.name}: ${problems.join("; ")}`);
  await page.close();
  console.log(`ok ${fixture.name}: ${drawn} routes, ${compared} marker positions within ${tolerancePx} px, ` +
              `${sample.length} tooltips, screenshot ${join(outDir, `viewer-${fixture.name}.png`)}`);
}

// A replanned plan with its events (`view --events`): the new task and the collapse are drawn apart, and
// the new task's tooltip says when it became known.
async function testReplanned(browser) {
  const outDir = resolve(args.out);
  mkdirSync(outDir, {recursive: true});
  const data = join(args.data, "..");
  const htmlFile = join(outDir, "viewer-replanned.html");
  execFileSync(args.rescueplan, ["view", join(data, "mission", "mission-15.json"),
                                 join(data, "replanning", "mission-15-lost-ugv.plan.json"),
                                 "--events", join(data, "replanning", "mission-15-lost-ugv.events.json"),
                                 "--out", htmlFile], {stdio: "inherit"});
  const page = await browser.newPage({viewport: {width: 1400, height: 900}});
  const problems = [];
  page.on("console", (m) => { if (m.type() === "error") problems.push(`console error: ${m.text()}`); });
  page.on("pageerror", (e) => problems.push(`page error: ${e.message}`));
  await page.goto(pathToFileURL(htmlFile).href);
  await page.waitForFunction(() => window.rescueplanViewer && window.rescueplanViewer.ready, null, {timeout: 10000});
  check(problems.length === 0, `replanned: ${problems.join("; ")}`);
  check(await page.locator('circle.task.new[data-task="new-3"]').count() === 1, "replanned: new-3 not drawn as a new task");
  check(await page.locator("#obstacles circle.obstacle.appears").count() === 1, "replanned: the collapse not drawn as appearing");
  const box = await page.locator('circle.task[data-task="new-3"]').boundingBox();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  const tooltip = page.locator("#tooltip");
  await tooltip.waitFor({state: "visible", timeout: 3000});
  const text = await tooltip.innerText();
  check(text.includes("known from 233.4 s"), `replanned: the tooltip of new-3 says "${text}"`);
  await page.screenshot({path: join(outDir, "viewer-replanned.png")});
  check(problems.length === 0, `replanned: ${problems.join("; ")}`);
  await page.close();
  console.log("ok replanned: the new task and the collapse drawn apart");
}

const browser = await playwright.chromium.launch({executablePath: chromium, headless: true,
                                                  args: ["--no-sandbox", "--disable-gpu"]});
try {
  for (const f of fixtures) await testFixture(browser, f);
  await testReplanned(browser);
} catch (e) {
  await browser.close();
  fail(e.stack || String(e));
}
await browser.close();
