// Shared by both pages: the embedded data, small DOM helpers, number formats and colours.
// window.dcReport is what a test (or a curious user at the console) reads back: the plots and
// the 3D view as drawn, and whether the page finished building.
"use strict";
const DC = {};
window.dcReport = { ready: false, kind: null, plots: [], histograms: [], scene: null };

DC.data = JSON.parse(document.getElementById("dc-data").textContent);

DC.el = function (tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "style") e.style.cssText = v;
    else if (k.startsWith("--")) e.style.setProperty(k, v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : String(c));
  return e;
};

DC.section = function (title, parent) {
  const s = DC.el("section", {}, DC.el("h2", {}, title));
  (parent || document.getElementById("main")).append(s);
  return s;
};

DC.finite = (v) => typeof v === "number" && Number.isFinite(v);

DC.fmt = function (v, digits) {
  if (!DC.finite(v)) return "–";
  if (digits === undefined) digits = Math.abs(v) >= 100 ? 1 : Math.abs(v) >= 1 ? 3 : 4;
  return v.toFixed(digits);
};

// The unit a summary field carries in its name (the JSON's convention: _m, _s, _m_s, _rad).
DC.unitOf = function (key) {
  if (key.endsWith("_m_s")) return "m/s";
  if (key.endsWith("_rad")) return "rad";
  if (key.endsWith("_m")) return "m";
  if (key.endsWith("_s")) return "s";
  return "";
};

DC.label = (key) => key.replace(/_(m_s|m|s|rad)$/, "").replace(/_/g, " ");

// One colour per mission phase, the same in the bands of the plots, the 3D path and the legend.
DC.phaseColours = {
  idle: "#b0b7bf", takeoff: "#4e79a7", goto_position: "#76b7b2", waypoints: "#59a14f",
  sonar_landing: "#edc948", retakeoff: "#9c755f", target_following: "#e15759",
  done: "#8c8c8c", failed: "#d62728", failsafe: "#ff9da7",
};
DC.phaseColour = (name) => DC.phaseColours[name] || "#bab0ac";

DC.palette = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#17becf", "#bcbd22"];

// Quantile of the finite values (linear between order statistics, as numpy's default).
DC.quantile = function (values, q) {
  const v = values.filter(DC.finite).sort((a, b) => a - b);
  if (v.length === 0) return NaN;
  const at = (v.length - 1) * q, lo = Math.floor(at), hi = Math.ceil(at);
  return v[lo] + (v[hi] - v[lo]) * (at - lo);
};
