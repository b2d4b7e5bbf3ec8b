// report.campaign_page: the campaign page of JSON-line files (two conditions named by their
// files, a third named by the lines' "condition" field, and a line that is not JSON) loads with
// no console error, names every condition with its successes, reports the broken line, and
// its histograms hold every run's touchdown error and flight time in its condition's series.
//   node campaign_page_test.mjs WORKDIR DRONECOURSE-REPORT FILE.jsonl...
import { execFileSync } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { launch, openReport } from "../../scripts/report_browser.mjs";
import { checkCampaignPage } from "./checks.mjs";

const [work, tool, ...fixtures] = process.argv.slice(2);
fs.mkdirSync(work, { recursive: true });
const named = path.join(work, "mixed.jsonl");
const first = JSON.parse(fs.readFileSync(fixtures[0], "utf8").split("\n")[0]);
fs.writeFileSync(named, JSON.stringify({ ...first, condition: "named_in_the_line" }) + "\n{\"mission\": \"full\", cut short\n");
const files = [...fixtures, named];
const html = path.join(work, "campaign.html");
execFileSync(tool, ["campaign", html, ...files]);

const context = await launch();
let failures;
try {
  const { page, problems } = await openReport(context, html);
  failures = [...problems, ...(await checkCampaignPage(page, files))];
} finally {
  await context.close();
}
for (const f of failures) console.log("FAIL: " + f);
console.log(failures.length ? `${failures.length} failures` : "campaign page ok");
process.exit(failures.length ? 1 : 0);
