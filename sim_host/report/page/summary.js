// The run's summary (the SITL's --json object): the referee's phases, then every figure it
// measured, each with the unit its name carries; figures the run did not have (null) are left out.
DC.drawSummary = function (parent, s) {
  const phases = DC.el("table", {}, DC.el("tr", {}, ...["phase", "result", "start (s)", "end (s)", "detail"].map((h) => DC.el("th", {}, h))));
  for (const p of s.phases || []) {
    const result = !p.reached ? "not reached" : p.success ? "ok" : "FAILED";
    phases.append(DC.el("tr", {}, DC.el("td", {}, p.name),
                        DC.el("td", { class: !p.reached ? "" : p.success ? "ok" : "bad" }, result),
                        DC.el("td", { class: "num" }, DC.fmt(p.start_s, 1)), DC.el("td", { class: "num" }, DC.fmt(p.end_s, 1)),
                        DC.el("td", {}, p.detail || "")));
  }
  parent.append(phases);
  const figures = DC.el("div", { class: "figures" });
  for (const [key, v] of Object.entries(s)) {
    if (!DC.finite(v) || ["seed"].includes(key)) continue;
    const unit = DC.unitOf(key);
    const text = Number.isInteger(v) && !unit ? String(v) : DC.fmt(v) + (unit ? " " + unit : "");  // counts stay whole
    figures.append(DC.el("div", {}, DC.el("b", {}, DC.label(key)), DC.el("span", {}, text)));
  }
  if (s.waypoint_times_s && s.waypoint_times_s.length)
    figures.append(DC.el("div", {}, DC.el("b", {}, "waypoints passed at"), DC.el("span", {}, s.waypoint_times_s.map((t) => DC.fmt(t, 1)).join(", ") + " s")));
  parent.append(DC.el("h2", { style: "margin-top:12px" }, "Figures"), figures);
  if (s.failsafes && s.failsafes.length) {
    const list = DC.el("table", {}, DC.el("tr", {}, DC.el("th", {}, "t (s)"), DC.el("th", {}, "condition"), DC.el("th", {}, "action")));
    for (const f of s.failsafes) list.append(DC.el("tr", {}, DC.el("td", { class: "num" }, DC.fmt(f.t_s, 1)), DC.el("td", {}, f.condition), DC.el("td", {}, f.action)));
    parent.append(DC.el("h2", { style: "margin-top:12px" }, "Failsafes"), list);
  }
};
