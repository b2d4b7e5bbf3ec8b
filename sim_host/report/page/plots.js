// The flight's time plots: each is a list of series, each series a label and the function that
// reads its value at sample i from the embedded columns (null: no value there). The columns
// are the CSV log's, every `stride`-th row.
DC.deg = (v) => (DC.finite(v) ? (v * 180) / Math.PI : null);
DC.col = (name, f) => (c, i) => { const v = c[name][i]; return DC.finite(v) ? (f ? f(v) : v) : null; };
DC.norm = (names) => (c, i) => {
  let s = 0;
  for (const n of names) { const v = c[n][i]; if (!DC.finite(v)) return null; s += v * v; }
  return Math.sqrt(s);
};
DC.diffNorm = (a, b) => (c, i) => {
  let s = 0;
  for (let k = 0; k < a.length; ++k) {
    const u = c[a[k]][i], v = c[b[k]][i];
    if (!DC.finite(u) || !DC.finite(v)) return null;
    s += (u - v) * (u - v);
  }
  return Math.sqrt(s);
};

DC.flightPlots = [
  { title: "Altitude", unit: "m", series: [
    ["height (truth)", DC.col("z", (v) => -v)],
    ["height (estimate)", DC.col("est_z", (v) => -v)],
    ["cargo bed's top (truth)", DC.col("bed_z", (v) => -v)]] },
  { title: "Speed", unit: "m/s", series: [
    ["horizontal speed (truth)", DC.norm(["vx", "vy"])],
    ["climb rate (truth)", DC.col("vz", (v) => -v)],
    ["speed relative to the bed", DC.col("bed_rel_speed")]] },
  { title: "Attitude", unit: "deg", series: [
    ["roll", DC.col("roll", DC.deg)], ["pitch", DC.col("pitch", DC.deg)], ["yaw", DC.col("yaw", DC.deg)],
    ["roll (estimate)", DC.col("est_roll", DC.deg)], ["pitch (estimate)", DC.col("est_pitch", DC.deg)],
    ["yaw (estimate)", DC.col("est_yaw", DC.deg)]] },
  { title: "Attitude error of the estimate", unit: "rad", series: [
    ["tilt error", DC.col("err_tilt")], ["yaw error", DC.col("err_yaw")]] },
  { title: "Position and velocity error of the estimate", unit: "m, m/s", series: [
    ["position error (m)", DC.col("err_pos")], ["velocity error (m/s)", DC.col("err_vel")]] },
  { title: "Truck tracking error", unit: "m", series: [
    ["|track - bed centre|", DC.diffNorm(["trk_x", "trk_y", "trk_z"], ["bed_x", "bed_y", "bed_z"])]] },
  { title: "Sonar", unit: "m", series: [
    ["sonar range", DC.col("sonar_m")], ["height above ground (truth)", DC.col("z", (v) => -v)]] },
  { title: "Gimbal", unit: "deg", series: [
    ["gimbal pitch", DC.col("gimbal_pitch", DC.deg)], ["gimbal yaw", DC.col("gimbal_yaw", DC.deg)]] },
];

DC.drawPlots = function (parent, d) {
  const c = d.columns, n = c.t_s.length;
  const grid = DC.el("div", { class: "grid" });
  parent.append(DC.phaseLegend(d.phases), grid);
  const plots = [];
  // Zooming one plot (drag a range) zooms them all; a double click resets.
  let syncing = false;
  const syncZoom = (u, key) => {
    if (key !== "x" || syncing) return;
    syncing = true;
    for (const q of plots) if (q.uplot !== u) q.uplot.setScale("x", { min: u.scales.x.min, max: u.scales.x.max });
    syncing = false;
  };
  for (const spec of DC.flightPlots) {
    const box = DC.el("div", { class: "plot" }, DC.el("h3", {}, `${spec.title} (${spec.unit})`));
    grid.append(box);
    const data = [c.t_s.slice()];
    for (const [, read] of spec.series) {
      const v = new Array(n);
      for (let i = 0; i < n; ++i) v[i] = read(c, i);
      data.push(v);
    }
    const width = Math.max(300, box.clientWidth || 560);
    const u = new uPlot({
      width, height: 230,
      cursor: { sync: { key: "dc-time", setSeries: false } },
      scales: { x: { time: false } },
      axes: [{ label: "time (s)" }, { label: spec.unit, size: 56 }],
      series: [{ label: "t (s)" }, ...spec.series.map(([label], k) => ({ label, stroke: DC.palette[k % DC.palette.length], width: 1.2, dash: label.includes("estimate") ? [5, 3] : undefined }))],
      plugins: [DC.phaseBands(d.phases)],
      // The cursor's instant is shown in the 3D view too (DC.showInstant, once it is drawn).
      hooks: { setScale: [syncZoom], setCursor: [(u) => { if (DC.showInstant && u.cursor.idx != null) DC.showInstant(u.cursor.idx); }] },
    }, data, box);
    plots.push({ title: spec.title, uplot: u, box });
  }
  window.addEventListener("resize", () => {
    for (const p of plots) p.uplot.setSize({ width: Math.max(300, p.box.clientWidth), height: 230 });
  });
  window.dcReport.plots = plots;
};
