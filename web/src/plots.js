// Line plots (uPlot): one plot object per <div>, its data replaced in place.
import uPlot from 'uplot';

export const COLORS = ['#1f6feb', '#d1242f', '#1a7f37', '#9a6700', '#8250df', '#bf3989', '#0a7e8c', '#57606a', '#e16f24', '#116329'];

/**
 * A uPlot in `div`: `xLabel`, `yLabel`, `series` = [{label, stroke?, dash?, points?}].
 * `.set(x, ys)` replaces the data (ys one array per series) and `.setSeries(series, x, ys)`
 * changes the series themselves (sweeps, comparisons). `opts.scatter` draws points only.
 */
export class Plot {
  constructor(div, { xLabel, yLabel, series = [], scatter = false, height } = {}) {
    this.div = div;
    this.xLabel = xLabel;
    this.yLabel = yLabel;
    this.scatter = scatter;
    this.height = height ?? Math.max(150, div.clientHeight || 220);
    this.u = null;
    this.series = series;
    this.data = [[], ...series.map(() => [])];
    this.make();
    new ResizeObserver(() => {
      const w = this.width();
      if (this.u && Math.abs(this.u.width - w) > 2) this.u.setSize({ width: w, height: this.height });
    }).observe(div);
  }

  width() {
    return Math.max(200, this.div.clientWidth || 400);
  }

  make() {
    if (this.u) this.u.destroy();
    const pts = this.scatter ? { show: true, size: 9 } : { show: false };
    this.u = new uPlot({
      width: this.width(),
      height: this.height,
      scales: { x: { time: false } },
      axes: [{ label: this.xLabel }, { label: this.yLabel, size: 60 }],
      legend: { live: false },
      series: [
        { label: this.xLabel },
        ...this.series.map((s, i) => ({
          label: s.label,
          stroke: s.stroke ?? COLORS[i % COLORS.length],
          dash: s.dash,
          width: s.width ?? 1.5,
          points: s.points ?? pts,
          paths: this.scatter ? () => null : undefined,
          spanGaps: false,
        })),
      ],
    }, this.data, this.div);
  }

  set(x, ys) {
    this.data = [x, ...ys];
    this.u.setData(this.data);
  }

  setSeries(series, x, ys) {
    this.series = series;
    this.data = [x, ...ys];
    this.make();
  }
}
