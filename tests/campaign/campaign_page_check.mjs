// campaign_page_check.mjs PAGE.html:FILE.jsonl[,FILE.jsonl]...: each campaign page loads in
// headless Chromium with no console error and shows what its JSON-line files hold: every
// condition with its successes, and histograms holding every run's touchdown error and flight
// time in its condition's series (tests/report/checks.mjs, which reads the files itself).
import { launch, openReport } from "../../scripts/report_browser.mjs";
import { checkCampaignPage } from "../report/checks.mjs";

const context = await launch();
const failures = [];
try {
  for (const pair of process.argv.slice(2)) {
    const [html, list] = pair.split(":");
    const { page, problems } = await openReport(context, html);
    for (const f of [...problems, ...(await checkCampaignPage(page, list.split(",")))]) failures.push(`${html}: ${f}`);
    await page.close();
  }
} finally {
  await context.close();
}
for (const f of failures) console.log("FAIL: " + f);
console.log(failures.length ? `${failures.length} failures` : `${process.argv.length - 2} campaign pages ok`);
process.exit(failures.length ? 1 : 0);
