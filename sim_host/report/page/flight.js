// The flight page: title, the 3D view beside the summary, then the time plots.
DC.flightPage = function (d) {
  let summary = {};
  try {
    summary = JSON.parse(d.summary_text);
  } catch (e) {
    DC.section("Summary unreadable").classList.add("warn");
  }
  const ok = summary.success ? "SUCCESS" : "FAILED";
  document.getElementById("title").textContent = `Flight report: mission ${summary.mission || "?"}, seed ${summary.seed ?? "?"}: ${ok}`;
  document.getElementById("subtitle").textContent =
    `outcome ${summary.outcome || "?"}${summary.outcome_reason ? " (" + summary.outcome_reason + ")" : ""}` +
    `${summary.failure_reason ? "; " + summary.failure_reason : ""}; ${DC.fmt(summary.sim_time_s, 1)} s simulated; ` +
    `${d.rows} log rows${d.stride > 1 ? `, 1 in ${d.stride} plotted` : ""}`;
  const row = DC.el("div", { class: "row" });
  document.getElementById("main").append(row);
  const view = DC.section("3D view", row);
  view.classList.add("scene");
  view.append(DC.el("p", { class: "hint" }, "Drag to turn, shift-drag or right-drag to pan, wheel to zoom; the plots' cursor is the black dot."));
  DC.drawSummary(DC.section("Summary", row), summary);
  const plots = DC.section("Time plots (drag to zoom all, double-click to reset)");
  DC.drawPlots(plots, d);
  try {
    DC.drawScene(view, d, summary);
  } catch (e) {
    view.append(DC.el("p", { class: "bad" }, "The 3D view could not be drawn: " + e.message));
    throw e;
  }
};
