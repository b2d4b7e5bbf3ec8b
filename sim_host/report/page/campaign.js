// The campaign page: runs read from JSON-line files (one SITL --json object a line), grouped by
// condition (the run's "condition" field, else the file's name without its extension), a
// success table with 95 % Wilson intervals and the histograms of touchdown errors and times.
DC.wilson = function (k, n, z = 1.96) {
  if (n === 0) return [NaN, NaN];
  const p = k / n, z2 = z * z, den = 1 + z2 / n;
  const centre = (p + z2 / (2 * n)) / den, half = (z * Math.sqrt((p * (1 - p)) / n + z2 / (4 * n * n))) / den;
  return [Math.max(0, centre - half), Math.min(1, centre + half)];
};

DC.campaignFigures = [
  { title: "Platform touchdown error", unit: "m", read: (r) => r.platform_touchdown_error_m },
  { title: "Cargo-bed touchdown offset", unit: "m", read: (r) => r.truck_touchdown_offset_m },
  { title: "Arrival over the search region to platform touchdown", unit: "s", read: (r) => r.platform_arrival_to_touchdown_s },
  { title: "First detection to touchdown on the truck", unit: "s", read: (r) => r.first_detection_to_touchdown_s },
  { title: "Sonar landing phase", unit: "s", read: (r) => DC.phaseTime(r, "sonar_landing") },
  { title: "Following phase", unit: "s", read: (r) => DC.phaseTime(r, "target_following") },
  { title: "Flight time", unit: "s", read: (r) => r.sim_time_s },
];

DC.phaseTime = function (run, name) {
  const p = (run.phases || []).find((q) => q.name === name);
  return p && p.success && DC.finite(p.start_s) && DC.finite(p.end_s) ? p.end_s - p.start_s : null;
};

DC.readCampaign = function (sources) {
  const conditions = new Map(), unreadable = [];
  for (const src of sources) {
    const fallback = src.file.replace(/^.*\//, "").replace(/\.(jsonl|json|ndjson|txt)$/, "");
    src.lines.forEach((line, k) => {
      let run;
      try {
        run = JSON.parse(line);
      } catch (e) {
        unreadable.push(`${src.file}:${src.numbers[k]}`);
        return;
      }
      const name = typeof run.condition === "string" && run.condition ? run.condition : fallback;
      if (!conditions.has(name)) conditions.set(name, []);
      conditions.get(name).push(run);
    });
  }
  return { conditions, unreadable };
};

DC.successTable = function (conditions) {
  const table = DC.el("table", {}, DC.el("tr", {}, ...["condition", "success", "95 % Wilson", "per phase (successes/runs)", "outcomes", "failures (seed: reason)"].map((h) => DC.el("th", {}, h))));
  for (const [name, runs] of conditions) {
    const ok = runs.filter((r) => r.success).length, [lo, hi] = DC.wilson(ok, runs.length);
    const phases = new Map(), outcomes = new Map();
    for (const r of runs) {
      for (const p of r.phases || []) {
        const e = phases.get(p.name) || [0, 0];
        phases.set(p.name, [e[0] + (p.success ? 1 : 0), e[1] + 1]);
      }
      outcomes.set(r.outcome || "?", (outcomes.get(r.outcome || "?") || 0) + 1);
    }
    const failures = runs.filter((r) => !r.success).slice(0, 8).map((r) => `${r.seed}: ${r.failure_reason}`);
    table.append(DC.el("tr", {}, DC.el("td", {}, name),
                       DC.el("td", { class: ok === runs.length ? "ok" : "bad" }, `${ok}/${runs.length} (${DC.fmt((100 * ok) / runs.length, 1)} %)`),
                       DC.el("td", {}, `${DC.fmt(100 * lo, 1)}-${DC.fmt(100 * hi, 1)} %`),
                       DC.el("td", {}, [...phases].map(([p, [k, n]]) => `${p} ${k}/${n}`).join(", ")),
                       DC.el("td", {}, [...outcomes].map(([o, n]) => `${o} ${n}`).join(", ")),
                       DC.el("td", {}, failures.join("; ") || "-")));
  }
  return table;
};

DC.campaignPage = function (d) {
  const { conditions, unreadable } = DC.readCampaign(d.sources);
  const runs = [...conditions.values()].reduce((n, r) => n + r.length, 0);
  document.getElementById("title").textContent = `Campaign report: ${runs} runs, ${conditions.size} conditions`;
  document.getElementById("subtitle").textContent = `from ${d.sources.map((s) => s.file).join(", ")}`;
  if (unreadable.length) {
    const warn = DC.section(`${unreadable.length} ${unreadable.length === 1 ? "line was" : "lines were"} not JSON and left out`);
    warn.classList.add("warn");
    warn.append(DC.el("p", {}, unreadable.slice(0, 20).join(", ")));
  }
  DC.section("Success per condition").append(DC.successTable(conditions));
  const grid = DC.el("div", { class: "grid" });
  DC.section("Touchdown errors and times per condition").append(grid);
  for (const f of DC.campaignFigures) {
    const groups = [...conditions].map(([name, rs]) => ({ name, values: rs.map(f.read).filter(DC.finite) })).filter((g) => g.values.length > 0);
    if (groups.length === 0) continue;
    window.dcReport.histograms.push(DC.drawHistogram(grid, f.title, f.unit, groups));
  }
  window.dcReport.runs = runs;
  window.dcReport.conditions = [...conditions.keys()];
  window.dcReport.unreadable = unreadable;
};
