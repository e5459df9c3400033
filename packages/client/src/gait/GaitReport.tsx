import { describeGaitInWords, naturalWalkProblems, type GaitReport } from '@crowdanim/core/schema';

const degrees = (rad: number) => `${((rad * 180) / Math.PI).toFixed(0)}°`;
const fixed = (value: number | null, digits: number, unit = '') => (value === null ? '–' : `${value.toFixed(digits)}${unit}`);
const percent = (ratio: number | null) => (ratio === null ? '–' : `${Math.round(ratio * 100)}%`);

/** The gait report's figures, each with its unit, in the order the words use them. */
export function gaitRows(report: GaitReport): [string, string][] {
  return [
    ['Speed', `${report.speed.toFixed(2)} m/s (${report.speedRatio.toFixed(2)} × Froude walking speed ${report.froudeSpeed.toFixed(2)} m/s)`],
    ['Cadence', `${report.cadence.toFixed(2)} steps/s`],
    ['Gait cycle', report.periodS === null ? 'no steady rhythm' : `${report.periodS.toFixed(2)} s (periodicity ${report.periodicity.toFixed(2)})`],
    ['Duty factor', percent(report.dutyFactor)],
    ['Left–right phase', report.phase === null ? '–' : `${report.phase.toFixed(2)} of a cycle (alternation ${fixed(report.alternation, 2)})`],
    ['Symmetry error', report.symmetryError === null ? '–' : `${degrees(report.symmetryError)} (${report.symmetryError.toFixed(3)} rad)`],
    ['Pelvis height', `${percent(report.pelvisHeight.mean)} of standing (lowest ${percent(report.pelvisHeight.min)})`],
    ['Torso tilt', `${degrees(report.tilt.mean)} ± ${degrees(report.tilt.spread)}, ${report.tilt.angularSpeed.toFixed(2)} rad/s`],
    ['Non-foot contacts', report.nonFootContacts.length === 0 ? 'none' : report.nonFootContacts.map((c) => `${c.body} ${c.seconds.toFixed(2)} s`).join(', ')],
    ['Foot clearance', fixed(report.footClearance, 3, ' m')],
    ['Cost of transport', fixed(report.costOfTransport, 3)],
  ];
}

/**
 * The gait report in words and numbers (core's describeGait), with the
 * verdict against core's natural-walk criteria: the solution page's and the
 * studio's "Gait" section.
 */
export function GaitReportView({ report, walking, label = 'Gait' }: { report: GaitReport; /** Whether the motion is meant to walk (a walking fitness preset): only then is it judged as a walk. */ walking: boolean; label?: string }) {
  const problems = naturalWalkProblems(report);
  return (
    <section className="gait-report" aria-label={label}>
      {walking ? (
        <p className="gait-verdict" data-testid="gait-verdict">
          {problems.length === 0 ? 'A natural walk: only the feet touch the ground, the pelvis stays up, the legs take turns and the torso is steady.' : `Not yet a natural walk: ${problems.join('; ')}.`}
        </p>
      ) : null}
      <p className="gait-words">{describeGaitInWords(report).join(' ')}</p>
      <details>
        <summary>Gait figures</summary>
        <dl className="facts">
          {gaitRows(report).map(([name, value]) => (
            <div key={name} className="fact">
              <dt>{name}</dt>
              <dd>{value}</dd>
            </div>
          ))}
        </dl>
      </details>
    </section>
  );
}
