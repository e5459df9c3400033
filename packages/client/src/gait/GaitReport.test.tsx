import { decodeClip, describeGait, getBuiltInSkeleton, parseExperimentConfig, resolveExperiment, runEpisode } from '@crowdanim/core/sim';
import { render, screen, within } from '@testing-library/react';
import { describe, expect, it } from 'vitest';
import { gaitRows, GaitReportView } from './GaitReport';

/** A real episode's report: the zero network holds the walker in its spawn pose for 4 s. */
function standingReport() {
  const config = parseExperimentConfig({ episodeSeconds: 4, fitness: { terminate: false } });
  const episode = runEpisode(config, new Float32Array(resolveExperiment(config).layout.genomeLength));
  return describeGait(decodeClip(episode.clip), getBuiltInSkeleton('walker'), { terms: episode.terms });
}

describe('GaitReportView', () => {
  it('says in words what the gait is, gives every figure with its unit, and judges a walk by the natural-walk criteria', () => {
    const report = standingReport();
    render(<GaitReportView report={report} walking label="Gait of the best" />);
    const region = screen.getByRole('region', { name: 'Gait of the best' });
    expect(within(region).getByTestId('gait-verdict').textContent).toMatch(/^Not yet a natural walk: it covers 0\.\d m in 4\.0 s, slower than 1 m\/s/);
    expect(region.textContent).toContain('Only the feet touch the ground.');
    expect(region.textContent).toMatch(/natural walking speed of 0\.90 m legs/);
    const rows = gaitRows(report);
    expect(rows.map(([name]) => name)).toEqual([
      'Speed',
      'Cadence',
      'Gait cycle',
      'Duty factor',
      'Left–right phase',
      'Symmetry error',
      'Pelvis height',
      'Torso tilt',
      'Non-foot contacts',
      'Foot clearance',
      'Cost of transport',
    ]);
    for (const [name, value] of rows) expect(within(region).getByText(name).nextElementSibling?.textContent).toBe(value);
    expect(Object.fromEntries(rows)['Non-foot contacts']).toBe('none');
    expect(Object.fromEntries(rows).Speed).toMatch(/m\/s \(.* × Froude walking speed 1\.49 m\/s\)/);
  });

  it('leaves the verdict out for a motion that is not meant to walk (stand, jump)', () => {
    render(<GaitReportView report={standingReport()} walking={false} />);
    expect(screen.queryByTestId('gait-verdict')).toBeNull();
    expect(screen.getByRole('region', { name: 'Gait' }).textContent).toContain('It covers');
  });
});
