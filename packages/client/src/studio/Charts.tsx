import type { GenerationStats } from '@crowdanim/core/sim';
import { useEffect, useMemo, useRef } from 'react';
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

/** Whole numbers on generation axes. */
const INTEGER_STEPS = [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 2000, 5000, 10000, 20000, 50000];

interface ChartProps {
  title: string;
  /** A text alternative: the chart's latest figures. */
  summary: string;
  data: uPlot.AlignedData;
  series: uPlot.Series[];
  xLabel: string;
  yLabel: string;
  bars?: boolean;
  integerX?: boolean;
}

const HEIGHT = 190;

/** One uPlot chart in a labelled region, resized with its container. */
function Chart({ title, summary, data, series, xLabel, yLabel, bars = false, integerX = false }: ChartProps) {
  const holder = useRef<HTMLDivElement>(null);
  const plot = useRef<uPlot | null>(null);

  useEffect(() => {
    const el = holder.current;
    if (!el) return;
    const width = Math.max(240, el.clientWidth || 480);
    const options: uPlot.Options = {
      width,
      height: HEIGHT,
      scales: {
        x: {
          time: false,
          // Bars are centred on their bins: leave half a bin of room at each end.
          ...(bars
            ? {
                range: (u: uPlot, min: number, max: number): uPlot.Range.MinMax => {
                  const n = u.data[0]?.length ?? 0;
                  const half = n > 1 ? (max - min) / (n - 1) / 2 : 0.5;
                  return [min - half, max + half];
                },
              }
            : {}),
        },
      },
      legend: { show: true, live: false },
      cursor: { drag: { x: false, y: false } },
      axes: [
        { label: xLabel, size: 36, labelSize: 18, ...(integerX ? { incrs: INTEGER_STEPS } : {}) },
        { label: yLabel, size: 56, labelSize: 18 },
      ],
      series: [{ label: xLabel }, ...series.map((s) => (bars ? { ...s, paths: uPlot.paths.bars!({ size: [0.9, 60] }), points: { show: false } } : s))],
    };
    plot.current = new uPlot(options, data, el);
    let observer: ResizeObserver | undefined;
    if (typeof ResizeObserver !== 'undefined') {
      observer = new ResizeObserver(() => {
        const w = Math.max(240, el.clientWidth);
        if (plot.current && Math.abs(plot.current.width - w) > 1) plot.current.setSize({ width: w, height: HEIGHT });
      });
      observer.observe(el);
    }
    return () => {
      observer?.disconnect();
      plot.current?.destroy();
      plot.current = null;
    };
    // The chart is built once per shape; data changes go through setData below.
    // eslint-disable-next-line react-hooks/exhaustive-deps
  }, [bars, series.length]);

  useEffect(() => {
    plot.current?.setData(data);
  }, [data]);

  return (
    // A figure named by its caption (not aria-label), so label look-ups such as "Population" find only the form field.
    <figure className="chart">
      <figcaption>{title}</figcaption>
      <div ref={holder} className="chart-plot" aria-hidden="true" />
      <p className="chart-summary">{summary}</p>
    </figure>
  );
}

const fmt = (n: number | undefined) => (n === undefined || !Number.isFinite(n) ? '–' : Math.abs(n) >= 1000 ? n.toExponential(2) : n.toFixed(3));

const FITNESS_SERIES: uPlot.Series[] = [
  { label: 'best', stroke: '#1f6feb', width: 2 },
  { label: 'mean', stroke: '#d4731c', width: 1.5 },
];
const HIST_SERIES: uPlot.Series[] = [{ label: 'candidates', stroke: '#2f6da3', fill: 'rgba(47,109,163,0.45)' }];
const RATE_SERIES: uPlot.Series[] = [{ label: 'evaluations/s', stroke: '#2c8a4b', width: 2 }];

/** Bins a population's fitness for the distribution chart. */
export function histogram(values: readonly number[], bins = 16): { centres: number[]; counts: number[] } {
  const finite = values.filter(Number.isFinite);
  if (finite.length === 0) return { centres: [], counts: [] };
  let min = Infinity;
  let max = -Infinity;
  for (const v of finite) {
    if (v < min) min = v;
    if (v > max) max = v;
  }
  if (max - min < 1e-9) {
    min -= 0.5;
    max += 0.5;
  }
  const width = (max - min) / bins;
  const counts = new Array<number>(bins).fill(0);
  for (const v of finite) counts[Math.min(bins - 1, Math.floor((v - min) / width))]!++;
  return { centres: counts.map((_, i) => min + (i + 0.5) * width), counts };
}

export function RunCharts({ history, population, rates }: { history: readonly GenerationStats[]; population: readonly number[]; rates: readonly number[] }) {
  const fitnessData = useMemo<uPlot.AlignedData>(
    () => [history.map((h) => h.generation + 1), history.map((h) => h.best), history.map((h) => h.mean)],
    [history],
  );
  const hist = useMemo(() => histogram(population), [population]);
  const histData = useMemo<uPlot.AlignedData>(() => [hist.centres, hist.counts], [hist]);
  const rateData = useMemo<uPlot.AlignedData>(() => [rates.map((_, i) => i + 1), [...rates]], [rates]);
  const last = history[history.length - 1];
  const lastRate = rates[rates.length - 1];
  return (
    <div className="charts">
      <Chart
        title="Fitness per generation"
        summary={last ? `Generation ${last.generation + 1}: best ${fmt(last.best)}, mean ${fmt(last.mean)}.` : 'No generation yet.'}
        data={fitnessData}
        series={FITNESS_SERIES}
        xLabel="generation"
        yLabel="fitness"
        integerX
      />
      <Chart
        title="Population fitness"
        summary={population.length ? `${population.length} candidates, from ${fmt(Math.min(...population))} to ${fmt(Math.max(...population))}.` : 'No generation yet.'}
        data={histData}
        series={HIST_SERIES}
        xLabel="fitness"
        yLabel="candidates"
        bars
      />
      <Chart
        title="Evaluation rate"
        summary={lastRate !== undefined ? `${lastRate.toFixed(1)} evaluations per second in the last generation.` : 'No generation yet.'}
        data={rateData}
        series={RATE_SERIES}
        xLabel="generation"
        yLabel="episodes/s"
        integerX
      />
    </div>
  );
}
