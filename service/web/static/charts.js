// Line charts on a 2D canvas: the loss curves and precision/recall against the threshold.

export const PALETTE = ["#2f6fb0", "#d9822b", "#3a9a5b", "#c0392b", "#8e5ab5", "#7f6a4d", "#d16ba5", "#6b7b8c"];

function ticks(lo, hi, n) {
  const step = Math.pow(10, Math.floor(Math.log10((hi - lo) / n || 1)));
  const nice = [1, 2, 5, 10].map((m) => m * step).find((s) => (hi - lo) / s <= n) || step * 10;
  const out = [];
  for (let v = Math.ceil(lo / nice) * nice; v <= hi + 1e-12; v += nice) out.push(+v.toPrecision(12));
  return out;
}

// series: [{name, xs, ys, colour, width}]; options: {logY, yMin, yMax, xLabel, yLabel, vline, format}
export function lineChart(canvas, series, options = {}) {
  const dpr = window.devicePixelRatio || 1;
  const w = canvas.clientWidth || 600,
    h = canvas.clientHeight || 260;
  canvas.width = w * dpr;
  canvas.height = h * dpr;
  const g = canvas.getContext("2d");
  g.scale(dpr, dpr);
  g.clearRect(0, 0, w, h);
  const pad = { l: 56, r: 12, t: 10, b: 34 };
  const f = options.logY ? (v) => Math.log10(Math.max(v, 1e-9)) : (v) => v;
  const xs = series.flatMap((s) => s.xs);
  const ys = series.flatMap((s) => s.ys.filter((v) => v !== null && isFinite(v) && (!options.logY || v > 0)));
  if (!xs.length || !ys.length) {
    g.fillStyle = "#777";
    g.font = "13px system-ui, sans-serif";
    g.fillText(options.empty || "no data yet", pad.l, h / 2);
    return;
  }
  const x0 = Math.min(...xs),
    x1 = Math.max(...xs, x0 + 1e-9);
  let y0 = options.yMin ?? f(Math.min(...ys)),
    y1 = options.yMax ?? f(Math.max(...ys));
  if (y1 - y0 < 1e-9) y1 = y0 + 1;
  const X = (v) => pad.l + ((v - x0) / (x1 - x0)) * (w - pad.l - pad.r);
  const Y = (v) => h - pad.b - ((f(v) - y0) / (y1 - y0)) * (h - pad.t - pad.b);
  g.strokeStyle = "#ddd";
  g.fillStyle = "#555";
  g.font = "11px system-ui, sans-serif";
  g.lineWidth = 1;
  for (const t of ticks(y0, y1, 5)) {
    const y = h - pad.b - ((t - y0) / (y1 - y0)) * (h - pad.t - pad.b);
    g.beginPath();
    g.moveTo(pad.l, y);
    g.lineTo(w - pad.r, y);
    g.stroke();
    const label = options.logY ? Number(Math.pow(10, t).toPrecision(2)).toString() : (options.format || String)(t);
    g.fillText(label, 4, y + 4);
  }
  for (const t of ticks(x0, x1, 6)) {
    g.fillText((options.formatX || String)(t), X(t) - 10, h - pad.b + 14);
  }
  g.fillText(options.xLabel || "", w / 2 - 20, h - 4);
  if (options.vline !== undefined) {
    g.strokeStyle = "#999";
    g.setLineDash([4, 4]);
    g.beginPath();
    g.moveTo(X(options.vline), pad.t);
    g.lineTo(X(options.vline), h - pad.b);
    g.stroke();
    g.setLineDash([]);
  }
  series.forEach((s, i) => {
    g.strokeStyle = s.colour || PALETTE[i % PALETTE.length];
    g.lineWidth = s.width || 1.5;
    g.beginPath();
    let pen = false;
    s.xs.forEach((x, j) => {
      const v = s.ys[j];
      if (v === null || !isFinite(v) || (options.logY && v <= 0)) {
        pen = false;
        return;
      }
      pen ? g.lineTo(X(x), Y(v)) : g.moveTo(X(x), Y(v));
      pen = true;
    });
    g.stroke();
  });
}

// A legend of coloured names, as HTML.
export function legend(series) {
  return series
    .map((s, i) => `<span class="key"><i style="background:${s.colour || PALETTE[i % PALETTE.length]}"></i>${s.name}</span>`)
    .join("");
}
