import { scenarioLabel, scenarioSchema, type SkeletonSpec } from '@crowdanim/core/schema';
import { useId, type ReactNode } from 'react';
import { Field, ParamControl } from './fields';
import type { FieldErrors, FieldKey, FormDraft } from './form-model';
import {
  COMBINES,
  MAX_PUSHES,
  MAX_SCENARIOS,
  newPushDraft,
  newRandomDraft,
  newScenarioDraft,
  RANDOM_FIELDS,
  scenarioInput,
  TERRAINS,
  terrainFields,
  withTerrainKind,
  type PushDraft,
  type RandomPushesDraft,
  type ScenarioDraft,
} from './scenario-model';
import { TerrainPreview } from './TerrainPreview';

export interface ScenariosEditorProps {
  draft: FormDraft;
  errors: FieldErrors;
  onChange(draft: FormDraft): void;
  /** The draft's skeleton (null: a custom one that does not parse yet): its bodies are what pushes can strike. */
  spec: SkeletonSpec | null;
}

/** The messages of a field, as an alert linked from its input. */
function Messages({ id, messages }: { id: string; messages: string[] | undefined }) {
  if (!messages) return null;
  return (
    <p className="field-error" id={id} role="alert">
      {messages.map((m, i) => (
        <span key={i}>{m}</span>
      ))}
    </p>
  );
}

interface CellProps {
  label: string;
  field: FieldKey;
  errors: FieldErrors;
  children(props: { 'aria-label': string; 'aria-invalid'?: true; 'aria-describedby'?: string }): ReactNode;
}

/** A table cell's control: named by aria-label (the column says it to the eye), its error below it. */
function Cell({ label, field, errors, children }: CellProps) {
  const id = useId();
  const messages = errors[field];
  return (
    <td className={messages ? 'invalid' : undefined}>
      {children({ 'aria-label': label, ...(messages ? { 'aria-invalid': true as const, 'aria-describedby': `${id}-error` } : {}) })}
      <Messages id={`${id}-error`} messages={messages} />
    </td>
  );
}

function BodyOptions({ bodies, value, fallback }: { bodies: readonly string[]; value: string; fallback?: string }) {
  return (
    <>
      {fallback !== undefined ? <option value="">{fallback}</option> : null}
      {bodies.map((name) => (
        <option key={name} value={name}>
          {name}
        </option>
      ))}
      {/* A loaded file's unknown body stays visible, so its error has something to point at. */}
      {value !== '' && !bodies.includes(value) ? <option value={value}>{value}</option> : null}
    </>
  );
}

interface ScenarioEditorProps {
  index: number;
  scenario: ScenarioDraft;
  errors: FieldErrors;
  spec: SkeletonSpec | null;
  seconds: number;
  onChange(scenario: ScenarioDraft): void;
  onRemove(): void;
}

function ScenarioEditor({ index, scenario, errors, spec, seconds, onChange, onRemove }: ScenarioEditorProps) {
  const n = index + 1;
  const key = `scenario.${index}` as const;
  const bodies = spec?.bodies.map((b) => b.name) ?? [];
  const pelvis = spec?.pelvis ?? bodies[0] ?? '';
  const input = scenarioInput(scenario, index).input;
  const parsed = scenarioSchema.safeParse(input);
  const autoLabel = parsed.success ? scenarioLabel((({ name: _name, ...unnamed }) => unnamed)(parsed.data)) : '';
  const setPush = (p: number, patch: Partial<PushDraft>) => onChange({ ...scenario, pushes: scenario.pushes.map((push, i) => (i === p ? { ...push, ...patch } : push)) });
  const setRandom = (patch: Partial<RandomPushesDraft>) => onChange({ ...scenario, random: { ...(scenario.random ?? newRandomDraft()), ...patch } });
  const groupId = useId();
  const fields = terrainFields(scenario.kind);

  return (
    <fieldset className="scenario" aria-describedby={errors[key] ? `${groupId}-error` : undefined}>
      <legend>Scenario {n}</legend>
      <div className="scenario-head">
        <Field label="Name" field={`${key}.name`} errors={errors} hint={autoLabel ? `blank: “${autoLabel}”` : 'optional'}>
          {(p) => <input {...p} type="text" autoComplete="off" maxLength={60} placeholder={autoLabel} value={scenario.name} onChange={(e) => onChange({ ...scenario, name: e.currentTarget.value })} />}
        </Field>
        <Field label="Terrain" field={`${key}.terrain`} errors={errors}>
          {(p) => (
            <select {...p} value={scenario.kind} onChange={(e) => onChange(withTerrainKind(scenario, e.currentTarget.value))}>
              {TERRAINS.map((kind) => (
                <option key={kind} value={kind}>
                  {kind}
                </option>
              ))}
              {!(TERRAINS as readonly string[]).includes(scenario.kind) ? <option value={scenario.kind}>{scenario.kind || '(none)'}</option> : null}
            </select>
          )}
        </Field>
      </div>
      {fields.length > 0 ? (
        <div className="terrain-params">
          {fields.map((param) => (
            <Field key={param.name} label={param.label} field={`${key}.terrain.${param.name}`} errors={errors} {...(param.hint ? { hint: param.hint } : {})}>
              {(p) => (
                <ParamControl control={p} param={param} value={scenario.terrain[param.name] ?? ''} onChange={(typed) => onChange({ ...scenario, terrain: { ...scenario.terrain, [param.name]: typed } })} />
              )}
            </Field>
          ))}
        </div>
      ) : null}
      <TerrainPreview scenario={input} spec={spec} seconds={seconds} label={`Terrain preview of scenario ${n}`} />

      <div className="pushes">
        {scenario.pushes.length > 0 ? (
          <table aria-label={`Pushes of scenario ${n}`}>
            <thead>
              <tr>
                <th scope="col">Time (s)</th>
                <th scope="col">Body</th>
                <th scope="col">Impulse x (N·s)</th>
                <th scope="col">Impulse y (N·s)</th>
                <th scope="col">
                  <span className="sr-only">Remove</span>
                </th>
              </tr>
            </thead>
            <tbody>
              {scenario.pushes.map((push, p) => (
                <tr key={p}>
                  <Cell label={`Push ${p + 1} time (s)`} field={`${key}.push.${p}.time`} errors={errors}>
                    {(c) => <input {...c} type="number" step="0.1" min="0" value={push.time} onChange={(e) => setPush(p, { time: e.currentTarget.value })} />}
                  </Cell>
                  <Cell label={`Push ${p + 1} body`} field={`${key}.push.${p}.body`} errors={errors}>
                    {(c) => (
                      <select {...c} value={push.body} onChange={(e) => setPush(p, { body: e.currentTarget.value })}>
                        <BodyOptions bodies={bodies} value={push.body} />
                      </select>
                    )}
                  </Cell>
                  <Cell label={`Push ${p + 1} impulse x (N·s)`} field={`${key}.push.${p}.x`} errors={errors}>
                    {(c) => <input {...c} type="number" step="1" placeholder="0" value={push.x} onChange={(e) => setPush(p, { x: e.currentTarget.value })} />}
                  </Cell>
                  <Cell label={`Push ${p + 1} impulse y (N·s)`} field={`${key}.push.${p}.y`} errors={errors}>
                    {(c) => <input {...c} type="number" step="1" placeholder="0" value={push.y} onChange={(e) => setPush(p, { y: e.currentTarget.value })} />}
                  </Cell>
                  <td>
                    <button
                      type="button"
                      className="remove-push"
                      onClick={() => onChange({ ...scenario, pushes: scenario.pushes.filter((_, i) => i !== p) })}
                      aria-label={`Remove push ${p + 1}`}
                      title={`Remove push ${p + 1}`}
                    >
                      ✕
                    </button>
                  </td>
                </tr>
              ))}
            </tbody>
          </table>
        ) : (
          <p className="hint">No pushes at set times.</p>
        )}
        <button type="button" onClick={() => onChange({ ...scenario, pushes: [...scenario.pushes, newPushDraft(pelvis)] })} disabled={scenario.pushes.length >= MAX_PUSHES}>
          Add push
        </button>
        <Messages id={`${groupId}-pushes-error`} messages={errors[`${key}.pushes`]} />
      </div>

      <div className="random-pushes">
        <label className="checkbox">
          <input type="checkbox" checked={scenario.random !== null} onChange={(e) => onChange({ ...scenario, random: e.currentTarget.checked ? newRandomDraft() : null })} />
          Seeded random pushes
        </label>
        {scenario.random ? (
          <div className="random-params">
            {RANDOM_FIELDS.map((param) => (
              <Field key={param.name} label={param.label} field={`${key}.random.${param.name}`} errors={errors} {...(param.hint ? { hint: param.hint } : {})}>
                {(p) => <ParamControl control={p} param={param} value={scenario.random![param.name]} onChange={(typed) => setRandom({ [param.name]: typed })} />}
              </Field>
            ))}
            <Field label="Random push body" field={`${key}.random.body`} errors={errors}>
              {(p) => (
                <select {...p} value={scenario.random!.body} onChange={(e) => setRandom({ body: e.currentTarget.value })}>
                  <BodyOptions bodies={bodies} value={scenario.random!.body} fallback={`the pelvis${spec ? ` (${spec.pelvis})` : ''}`} />
                </select>
              )}
            </Field>
            <Messages id={`${groupId}-random-error`} messages={errors[`${key}.random`]} />
          </div>
        ) : null}
      </div>
      <Messages id={`${groupId}-error`} messages={errors[key]} />
      <button type="button" className="remove-scenario" onClick={onRemove} aria-label={`Remove scenario ${n}`}>
        Remove scenario
      </button>
    </fieldset>
  );
}

/**
 * "Scenarios": the situations every genome is evaluated in (core's
 * ExperimentConfig.scenarios): none means flat ground without pushes, as
 * before scenarios existed. Up to MAX_SCENARIOS, each with its terrain,
 * pushes, seeded random pushes and a preview; "Across scenarios" says how
 * their fitnesses combine.
 */
export function ScenariosEditor({ draft, errors, onChange, spec }: ScenariosEditorProps) {
  const seconds = Number(draft.episodeSeconds) > 0 ? Number(draft.episodeSeconds) : 10;
  const setScenarios = (scenarios: ScenarioDraft[]) => onChange({ ...draft, scenarios });
  return (
    <>
      <p className="hint">
        {draft.scenarios.length === 0
          ? 'None: every episode runs on flat ground without pushes. Add a scenario to evaluate each genome on stairs, slopes, rough ground or gaps, and with pushes.'
          : `Each genome runs one episode per scenario; the best's animation shows scenario 1.`}
      </p>
      {draft.scenarios.map((scenario, i) => (
        <ScenarioEditor
          key={i}
          index={i}
          scenario={scenario}
          errors={errors}
          spec={spec}
          seconds={seconds}
          onChange={(next) => setScenarios(draft.scenarios.map((s, j) => (j === i ? next : s)))}
          onRemove={() => setScenarios(draft.scenarios.filter((_, j) => j !== i))}
        />
      ))}
      <button type="button" onClick={() => setScenarios([...draft.scenarios, newScenarioDraft()])} disabled={draft.scenarios.length >= MAX_SCENARIOS}>
        Add scenario
      </button>
      {draft.scenarios.length >= MAX_SCENARIOS ? <span className="hint"> At most {MAX_SCENARIOS} scenarios.</span> : null}
      {errors.scenarios ? <Messages id="scenarios-error" messages={errors.scenarios} /> : null}
      {draft.scenarios.length > 0 || draft.acrossScenarios !== '' ? (
        <Field label="Across scenarios" field="acrossScenarios" errors={errors} hint="a genome's fitness: the mean of its scenarios' fitnesses, or the worst of them">
          {(p) => (
            <select {...p} value={draft.acrossScenarios || 'mean'} onChange={(e) => onChange({ ...draft, acrossScenarios: e.currentTarget.value })}>
              {COMBINES.map((c) => (
                <option key={c} value={c}>
                  {c}
                </option>
              ))}
              {draft.acrossScenarios !== '' && !(COMBINES as readonly string[]).includes(draft.acrossScenarios) ? <option value={draft.acrossScenarios}>{draft.acrossScenarios}</option> : null}
            </select>
          )}
        </Field>
      ) : null}
    </>
  );
}
