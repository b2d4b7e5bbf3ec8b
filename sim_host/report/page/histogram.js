// Histograms drawn with uPlot: shared bins for every condition, one stepped, filled series per
// condition, so the distributions can be compared on one axis.
DC.bins = function (groups, count) {
  const all = groups.flatMap((g) => g.values).filter(DC.finite);
  let lo = Math.min(...all), hi = Math.max(...all);
  if (!(hi > lo)) { lo -= 0.5; hi += 0.5; }
  const width = (hi - lo) / count;
  const edges = Array.from({ length: count + 1 }, (_, k) => lo + k * width);
  const counts = groups.map((g) => {
    const c = new Array(count + 1).fill(0);  // the last entry closes the stepped line
    for (const v of g.values) if (DC.finite(v)) c[Math.min(count - 1, Math.floor((v - lo) / width))] += 1;
    c[count] = c[count - 1];
    return c;
  });
  return { edges, counts };
};

DC.drawHistogram = function (parent, title, unit, groups) {
  const box = DC.el("div", { class: "plot" }, DC.el("h3", {}, `${title} (${unit})`));
  parent.append(box);
  const { edges, counts } = DC.bins(groups, 20);
  const stepped = uPlot.paths.stepped({ align: 1 });
  const u = new uPlot({
    width: Math.max(300, box.clientWidth || 560), height: 220,
    scales: { x: { time: false } },
    axes: [{ label: unit }, { label: "runs", size: 50 }],
    series: [{ label: unit }, ...groups.map((g, k) => ({
      label: g.name, stroke: DC.palette[k % DC.palette.length], fill: DC.palette[k % DC.palette.length] + "33", width: 1.5, paths: stepped, points: { show: false },
    }))],
  }, [edges, ...counts], box);
  const summary = DC.el("table", {}, DC.el("tr", {}, ...["condition", "runs", "median", "p90", "max"].map((h) => DC.el("th", {}, h))));
  for (const g of groups) {
    const v = g.values.filter(DC.finite);
    summary.append(DC.el("tr", {}, DC.el("td", {}, g.name), DC.el("td", { class: "num" }, v.length),
                         ...[0.5, 0.9, 1].map((q) => DC.el("td", { class: "num" }, DC.fmt(DC.quantile(v, q))))));
  }
  box.append(summary);
  return { title, uplot: u, values: Object.fromEntries(groups.map((g) => [g.name, g.values.filter(DC.finite).length])) };
};
