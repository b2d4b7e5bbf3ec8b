// What a report page must show, checked against the files it was made from (the CSV log and
// the JSON summary, the JSON-line files of a campaign), read here independently of the page.
// Each check returns a list of failures, empty when the page is right.
import fs from "node:fs";

// firmware/msg/mission_phase.hpp, in enum order (the CSV's phase column is the number).
export const PHASE_NAMES = ["idle", "takeoff", "goto_position", "waypoints", "sonar_landing", "retakeoff",
                            "target_following", "done", "failed", "failsafe"];

export function readCsv(path) {
  const lines = fs.readFileSync(path, "utf8").split("\n");
  if (lines[lines.length - 1] === "") lines.pop();
  const header = lines[0].split(",");
  const rows = lines.slice(1).map((l) => l.split(","));
  const index = Object.fromEntries(header.map((h, k) => [h, k]));
  // A field as a number, null where the log has none (empty, nan).
  const num = (row, name) => { const v = Number.parseFloat(rows[row][index[name]]); return Number.isFinite(v) ? v : null; };
  return { header, rows, num };
}

const deg = (v) => (v === null ? null : (v * 180) / Math.PI);
const norm = (vs) => (vs.some((v) => v === null) ? null : Math.hypot(...vs));

// Each plot's series, and its first series' value at a CSV row, computed here from the log.
export const EXPECTED_PLOTS = [
  ["Altitude", ["height (truth)", "height (estimate)", "cargo bed's top (truth)"], (c, r) => -c.num(r, "z")],
  ["Speed", ["horizontal speed (truth)", "climb rate (truth)", "speed relative to the bed"], (c, r) => norm([c.num(r, "vx"), c.num(r, "vy")])],
  ["Attitude", ["roll", "pitch", "yaw", "roll (estimate)", "pitch (estimate)", "yaw (estimate)"], (c, r) => deg(c.num(r, "roll"))],
  ["Attitude error of the estimate", ["tilt error", "yaw error"], (c, r) => c.num(r, "err_tilt")],
  ["Position and velocity error of the estimate", ["position error (m)", "velocity error (m/s)"], (c, r) => c.num(r, "err_pos")],
  ["Truck tracking error", ["|track - bed centre|"],
   (c, r) => norm(["x", "y", "z"].map((a) => (c.num(r, "trk_" + a) === null ? null : c.num(r, "trk_" + a) - c.num(r, "bed_" + a))))],
  ["Sonar", ["sonar range", "height above ground (truth)"], (c, r) => c.num(r, "sonar_m")],
  ["Gimbal", ["gimbal pitch", "gimbal yaw"], (c, r) => deg(c.num(r, "gimbal_pitch"))],
];

// Runs of equal phase over every row of the log, as the page must mark them.
export function csvPhases(csv) {
  const out = [];
  for (let r = 0; r < csv.rows.length; ++r) {
    const name = PHASE_NAMES[csv.num(r, "phase")], t = csv.num(r, "t_s");
    if (out.length && out[out.length - 1].name === name) continue;
    if (out.length) out[out.length - 1].end_s = t;
    out.push({ name, start_s: t, end_s: null });
  }
  if (out.length) out[out.length - 1].end_s = csv.num(csv.rows.length - 1, "t_s");
  return out;
}

const close = (a, b) => (a === null || b === null ? a === b : Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(b)));

// The 3D view's canvas as pixels: how many distinct colours (5 bits a channel) and how much of
// it is the background colour (its top-left pixel).
async function canvasPixels(page) {
  return page.evaluate(() => {
    const s = window.dcReport.scene;
    if (!s) return null;
    const copy = document.createElement("canvas");
    copy.width = s.canvas.width;
    copy.height = s.canvas.height;
    const g = copy.getContext("2d");
    g.drawImage(s.canvas, 0, 0);
    const px = g.getImageData(0, 0, copy.width, copy.height).data;
    const colours = new Set();
    let background = 0;
    for (let i = 0; i < px.length; i += 4) {
      colours.add(((px[i] >> 3) << 10) | ((px[i + 1] >> 3) << 5) | (px[i + 2] >> 3));
      if (px[i] === px[0] && px[i + 1] === px[1] && px[i + 2] === px[2]) ++background;
    }
    return { width: copy.width, height: copy.height, colours: colours.size, background: background / (px.length / 4), frames: s.frames() };
  });
}

export async function checkFlightPage(page, csv, summary) {
  const fail = [];
  const got = await page.evaluate(() => ({
    kind: window.dcReport.kind, rows: DC.data.rows, stride: DC.data.stride, phases: DC.data.phases,
    plots: window.dcReport.plots.map((p) => ({
      title: p.title, labels: p.uplot.series.slice(1).map((s) => s.label), lengths: p.uplot.data.map((a) => a.length),
      t: p.uplot.data[0], first: p.uplot.data[1], bands: (p.uplot.dcBands || []).map((b) => b.name),
    })),
    legend: [...document.querySelectorAll(".phases span")].map((e) => e.textContent),
    text: document.body.innerText,
  }));
  if (got.kind !== "flight") fail.push(`page kind ${got.kind}, not flight`);
  const rows = csv.rows.length;
  if (got.rows !== rows) fail.push(`page says ${got.rows} log rows, the CSV has ${rows}`);
  const stride = Math.max(1, Math.ceil(rows / 4000));
  if (got.stride !== stride) fail.push(`stride ${got.stride}, expected ${stride} for ${rows} rows`);
  const n = Math.ceil(rows / stride);

  const phases = csvPhases(csv);
  const names = phases.map((p) => p.name);
  if (JSON.stringify(got.phases.map((p) => p.name)) !== JSON.stringify(names)) fail.push(`phases ${got.phases.map((p) => p.name)}, the CSV has ${names}`);
  phases.forEach((p, k) => {
    const q = got.phases[k];
    if (q && (!close(q.start_s, p.start_s) || !close(q.end_s, p.end_s))) fail.push(`phase ${p.name}: ${q.start_s}-${q.end_s} s, the CSV ${p.start_s}-${p.end_s} s`);
  });
  for (const name of new Set(names)) {
    if (!got.legend.includes(name.replace(/_/g, " "))) fail.push(`phase ${name} missing from the phase legend`);
  }

  for (const [title, labels, firstOf] of EXPECTED_PLOTS) {
    const p = got.plots.find((q) => q.title === title);
    if (!p) { fail.push(`no plot "${title}"`); continue; }
    if (JSON.stringify(p.labels) !== JSON.stringify(labels)) fail.push(`${title}: series ${JSON.stringify(p.labels)}, expected ${JSON.stringify(labels)}`);
    if (p.lengths.some((l) => l !== n)) fail.push(`${title}: ${p.lengths} points, expected ${n} (${rows} rows, every ${stride}th)`);
    let wrong = 0, firstWrong = "";
    for (let j = 0; j < Math.min(n, p.t.length); ++j) {
      const r = j * stride, want = firstOf(csv, r);
      if (!close(p.t[j], csv.num(r, "t_s")) || !close(p.first[j], want)) {
        if (!wrong++) firstWrong = `row ${r}: t ${p.t[j]} vs ${csv.num(r, "t_s")}, ${labels[0]} ${p.first[j]} vs ${want}`;
      }
    }
    if (wrong) fail.push(`${title}: ${wrong} samples differ from the CSV, first at ${firstWrong}`);
    if (JSON.stringify(p.bands) !== JSON.stringify(names)) fail.push(`${title}: phase bands ${JSON.stringify(p.bands)}, expected ${JSON.stringify(names)}`);
  }

  for (const ph of summary.phases) {
    if (!got.text.includes(ph.name)) fail.push(`summary table lacks phase ${ph.name}`);
  }
  if (!got.text.includes(summary.success ? "SUCCESS" : "FAILED")) fail.push("the title does not say how the run ended");

  const px = await canvasPixels(page);
  if (!px) {
    fail.push("no 3D view");
  } else {
    if (px.width < 300 || px.height < 200) fail.push(`3D canvas ${px.width}x${px.height}, too small`);
    if (px.frames < 1) fail.push("3D view never rendered");
    if (px.colours < 8) fail.push(`3D canvas has ${px.colours} colours: blank or nearly`);
    if (px.background > 0.97) fail.push(`3D canvas is ${(100 * px.background).toFixed(1)} % background`);
  }
  return fail;
}

// The runs of JSON-line files as the campaign page must group them.
export function readRuns(files) {
  const conditions = new Map();
  let unreadable = 0;
  for (const f of files) {
    const fallback = f.replace(/^.*\//, "").replace(/\.jsonl$/, "");
    for (const line of fs.readFileSync(f, "utf8").split("\n")) {
      if (!line.trim()) continue;
      let run;
      try { run = JSON.parse(line); } catch (e) { ++unreadable; continue; }
      const name = run.condition || fallback;
      if (!conditions.has(name)) conditions.set(name, []);
      conditions.get(name).push(run);
    }
  }
  return { conditions, unreadable };
}

export async function checkCampaignPage(page, files) {
  const fail = [];
  const { conditions, unreadable } = readRuns(files);
  const got = await page.evaluate(() => ({
    kind: window.dcReport.kind, conditions: window.dcReport.conditions, unreadable: (window.dcReport.unreadable || []).length,
    hist: window.dcReport.histograms.map((h) => ({ title: h.title, labels: h.uplot.series.slice(1).map((s) => s.label), data: h.uplot.data })),
    text: document.body.innerText,
  }));
  if (got.kind !== "campaign") fail.push(`page kind ${got.kind}, not campaign`);
  const names = [...conditions.keys()];
  if (JSON.stringify(got.conditions) !== JSON.stringify(names)) fail.push(`conditions ${JSON.stringify(got.conditions)}, expected ${JSON.stringify(names)}`);
  if (got.unreadable !== unreadable) fail.push(`${got.unreadable} unreadable lines reported, the files have ${unreadable}`);
  for (const [name, runs] of conditions) {
    const ok = runs.filter((r) => r.success).length;
    if (!got.text.includes(`${ok}/${runs.length}`)) fail.push(`success table lacks ${name}'s ${ok}/${runs.length}`);
  }
  const figures = [["Platform touchdown error", (r) => r.platform_touchdown_error_m],
                   ["Cargo-bed touchdown offset", (r) => r.truck_touchdown_offset_m],
                   ["Flight time", (r) => r.sim_time_s]];
  for (const [title, read] of figures) {
    const h = got.hist.find((q) => q.title === title);
    const want = names.map((c) => [c, conditions.get(c).map(read).filter((v) => typeof v === "number")]).filter(([, v]) => v.length);
    if (!want.length) continue;
    if (!h) { fail.push(`no histogram "${title}"`); continue; }
    if (JSON.stringify(h.labels) !== JSON.stringify(want.map(([c]) => c))) fail.push(`${title}: series ${JSON.stringify(h.labels)}, expected ${JSON.stringify(want.map(([c]) => c))}`);
    const edges = h.data[0];
    want.forEach(([c, values], k) => {
      const counts = h.data[k + 1] || [];
      const total = counts.slice(0, edges.length - 1).reduce((a, b) => a + b, 0);
      if (total !== values.length) fail.push(`${title}, ${c}: the bars hold ${total} runs, the files ${values.length}`);
      if (Math.min(...values) < edges[0] - 1e-9 || Math.max(...values) > edges[edges.length - 1] + 1e-9) fail.push(`${title}, ${c}: values outside the bins`);
    });
  }
  return fail;
}
