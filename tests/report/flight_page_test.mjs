// report.flight_page: a SITL flight with --report; its page, in headless Chromium, loads with
// no console error and no request outside the file, draws the 3D view (pixels: not blank, many
// colours), has the expected plots with the CSV's series and point counts, marks the phases,
// and shows the plots' cursor in the 3D view.
//   node flight_page_test.mjs WORKDIR SITL [SITL ARGS...]
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { launch, openReport } from "../../scripts/report_browser.mjs";
import { checkFlightPage, readCsv } from "./checks.mjs";

const [work, sitl, ...args] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
const csvPath = path.join(work, "flight.csv"), html = path.join(work, "flight.html");
const started = Date.now();
const out = execFileSync(sitl, [...args, "--log", csvPath, "--report", html, "--json"], { encoding: "utf8" });
const summary = JSON.parse(out.trim().split("\n").pop());
console.log(`flight: ${summary.mission} seed ${summary.seed}, ${summary.success ? "success" : "failed"}; page ${(fs.statSync(html).size / 1e6).toFixed(2)} MB`);

const context = await launch();
let failures;
try {
  const { page, problems } = await openReport(context, html);
  failures = [...problems, ...(await checkFlightPage(page, readCsv(csvPath), summary))];
  // The plots' cursor moves the 3D view's marker: the view draws again.
  const before = await page.evaluate(() => window.dcReport.scene && window.dcReport.scene.frames());
  const over = await page.evaluate(() => { const o = window.dcReport.plots[0].uplot.over; o.scrollIntoView(); const r = o.getBoundingClientRect(); return [r.x + r.width * 0.7, r.y + r.height / 2]; });
  await page.mouse.move(over[0], over[1]);
  await page.waitForTimeout(300);
  const after = await page.evaluate(() => window.dcReport.scene && window.dcReport.scene.frames());
  if (!(after > before)) failures.push(`the plots' cursor did not redraw the 3D view (${before} -> ${after} frames)`);
} finally {
  await context.close();
}
for (const f of failures) console.log("FAIL: " + f);
console.log(failures.length ? `${failures.length} failures` : `flight page ok (${((Date.now() - started) / 1000).toFixed(1)} s)`);
process.exit(failures.length ? 1 : 0);
