// report.flight_page: a SITL flight with --report; its page, in headless Chromium, loads with
// no console error and no request outside the file, draws the 3D view (pixels: not blank, many
// colours), has the expected plots with the CSV's series and point counts, and marks the phases.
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
} finally {
  await context.close();
}
for (const f of failures) console.log("FAIL: " + f);
console.log(failures.length ? `${failures.length} failures` : `flight page ok (${((Date.now() - started) / 1000).toFixed(1)} s)`);
process.exit(failures.length ? 1 : 0);
