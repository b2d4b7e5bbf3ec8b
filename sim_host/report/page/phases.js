// The mission's phases on the time plots: a shaded band per phase, named at its top, drawn
// under the series. Each plot keeps the bands it drew (u.dcBands) so a test can check them.
DC.phaseBands = function (phases) {
  return {
    hooks: {
      drawClear: [(u) => {
        const ctx = u.ctx, top = u.bbox.top, h = u.bbox.height;
        u.dcBands = [];
        ctx.save();
        ctx.font = `${Math.round(10 * devicePixelRatio)}px system-ui, sans-serif`;
        ctx.textBaseline = "top";
        ctx.textAlign = "left";  // uPlot leaves the alignment of its last axis label
        for (const p of phases) {
          const x0 = Math.max(u.bbox.left, u.valToPos(p.start_s, "x", true));
          const x1 = Math.min(u.bbox.left + u.bbox.width, u.valToPos(p.end_s, "x", true));
          if (!(x1 > x0)) continue;
          ctx.globalAlpha = 0.16;
          ctx.fillStyle = DC.phaseColour(p.name);
          ctx.fillRect(x0, top, x1 - x0, h);
          ctx.globalAlpha = 0.8;
          ctx.fillStyle = "#333";
          const name = p.name.replace(/_/g, " ");
          if (ctx.measureText(name).width < x1 - x0 - 4) ctx.fillText(name, x0 + 3, top + 2);
          u.dcBands.push({ name: p.name, x0, x1 });
        }
        ctx.restore();
      }],
    },
  };
};

DC.phaseLegend = function (phases) {
  const seen = [...new Set(phases.map((p) => p.name))];
  return DC.el("div", { class: "phases" }, "phases:",
               ...seen.map((n) => DC.el("span", { "--c": DC.phaseColour(n) + "55" }, n.replace(/_/g, " "))));
};
