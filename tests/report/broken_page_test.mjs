// report.checks_catch_broken_pages: the page checks of the other report tests, run on pages
// broken on purpose (one fault each, made by editing a good page's inlined script): every one
// must be caught, else those tests could pass on a broken page.
//   node broken_page_test.mjs WORKDIR SITL DRONECOURSE-REPORT FILE.jsonl...
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { launch, openReport } from "../../scripts/report_browser.mjs";
import { checkCampaignPage, checkFlightPage, readCsv } from "./checks.mjs";

const [work, sitl, tool, ...fixtures] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
const csvPath = path.join(work, "flight.csv"), html = path.join(work, "flight.html");
const out = execFileSync(sitl, ["--mission", "sonar_landing", "--seed", "2", "--log", csvPath, "--report", html, "--json"], { encoding: "utf8" });
const summary = JSON.parse(out.trim().split("\n").pop());
const csv = readCsv(csvPath);
const campaign = path.join(work, "campaign.html");
execFileSync(tool, ["campaign", campaign, ...fixtures]);

// [name, page, text in it, its replacement]
const faults = [
  ["no 3D view drawn", html, "DC.drawScene(view, d, summary);", ""],
  ["3D view drawn blank", html, "const render = () => { renderer.render(scene, camera);", "const render = () => { renderer.render(new THREE.Scene(), camera);"],
  ["phases not marked", html, "plugins: [DC.phaseBands(d.phases)],", ""],
  ["a series renamed", html, "\"height (truth)\"", "\"height\""],
  ["a sample dropped", html, "const data = [c.t_s.slice()];", "const data = [c.t_s.slice(1)];"],
  ["an error in the console", html, "window.dcReport.ready = true;", "console.error('broken'); window.dcReport.ready = true;"],
  ["a run lost from a histogram", campaign, "c[count] = c[count - 1];", "c[0] -= 1; c[count] = c[count - 1];"],
];

// Two pages at a time: each load is mostly the browser parsing three.js and starting WebGL.
async function tryFault([name, good, from, to], k) {
  const text = fs.readFileSync(good, "utf8");
  if (!text.includes(from)) return `${name}: the page no longer holds ${JSON.stringify(from)}`;
  const broken = path.join(work, `broken-${k}.html`);
  fs.writeFileSync(broken, text.replace(from, to));
  const { page, problems } = await openReport(context, broken);
  const found = [...problems, ...(good === html ? await checkFlightPage(page, csv, summary) : await checkCampaignPage(page, fixtures))];
  await page.close();
  console.log(`${found.length ? "caught" : "MISSED"}: ${name}${found.length ? " (" + found[0] + ")" : ""}`);
  return found.length ? null : name;
}

const context = await launch();
const missed = [];
try {
  for (let k = 0; k < faults.length; k += 2) {
    const results = await Promise.all(faults.slice(k, k + 2).map((f, j) => tryFault(f, k + j)));
    missed.push(...results.filter((r) => r));
  }
} finally {
  await context.close();
}
for (const m of missed) console.log("FAIL: " + m);
process.exit(missed.length ? 1 : 0);
