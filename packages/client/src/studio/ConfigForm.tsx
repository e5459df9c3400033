import { CONFIG_PRESETS, parseSkeletonSpec } from '@crowdanim/core/schema';
import { lazy, memo, Suspense, useId, useMemo, useState, type ChangeEvent } from 'react';
import { Field, ParamControl } from './fields';
import {
  ACTUATION_CHOICES,
  CLOCK_CHOICES,
  BUILT_IN_SKELETONS,
  CONFIG_PRESET_IDS,
  CUSTOM,
  NOISES,
  OBSERVATIONS,
  optimizerChoices,
  optimizerParams,
  PRESETS,
  presetDraft,
  presetWeight,
  skeletonTemplate,
  TERMS,
  withOptimizer,
  type FieldErrors,
  type FormDraft,
} from './form-model';
import type { CrowdCriticState } from './crowd-critic';
import { CrowdCriticControl } from './CrowdCriticControl';
import { draftSkeleton } from './scenario-model';
import { ScenariosEditor } from './ScenariosEditor';

/** The visual skeleton editor: a chunk of its own, loaded when a custom skeleton is first drawn. */
const SkeletonEditor = lazy(() => import('../editor/SkeletonEditor'));

export interface ConfigFormProps {
  draft: FormDraft;
  errors: FieldErrors;
  onChange(draft: FormDraft): void;
  /** Disables editing (e.g. while a file is read). */
  disabled?: boolean;
  /** The server's critic ("Naturalness from the crowd"); without it the form only says whether the draft carries a critic. */
  crowdCritic?: CrowdCriticState;
}

/**
 * "Start from": each of core's CONFIG_PRESETS replaces the whole draft, with
 * its description as the button's help text. The draft's config version is
 * shown, not edited: it is what the config's unset fields default to, and
 * only a preset (or a loaded config) changes it.
 */
function StartFrom({ version, disabled, onPick }: { version: unknown; disabled: boolean; onPick(id: (typeof CONFIG_PRESET_IDS)[number]): void }) {
  const id = useId();
  return (
    <fieldset disabled={disabled} className="start-from">
      <legend>Start from</legend>
      <ul className="start-from-presets">
        {CONFIG_PRESET_IDS.map((preset) => (
          <li key={preset}>
            <button type="button" aria-describedby={`${id}-${preset}`} onClick={() => onPick(preset)}>
              <span className="sr-only">Preset: </span>
              {CONFIG_PRESETS[preset].label}
            </button>
            <span className="hint" id={`${id}-${preset}`}>
              {CONFIG_PRESETS[preset].description}
            </span>
          </li>
        ))}
      </ul>
      <p className="hint config-version">Config version {String(version)}</p>
    </fieldset>
  );
}

/** "Torso and 4 more bodies, 4 joints: valid", or the first problem: the line beside the editor's button. */
function skeletonInWords(spec: ReturnType<typeof draftSkeleton>, problems: readonly string[] | undefined): string {
  const problem = problems?.[0];
  if (problem) return `Not valid yet: ${problem}`;
  if (!spec) return 'No skeleton yet.';
  return `${spec.id}: ${spec.bodies.length} bodies, ${spec.joints.length} joints.`;
}

/** The ExperimentConfig form: every field of the config, validated as the user types. */
/** Memoised: its props stay the same while a run reports generation after generation, so the long form is not re-rendered each time. */
export const ConfigForm = memo(function ConfigForm({ draft, errors, onChange, disabled = false, crowdCritic }: ConfigFormProps) {
  const set = <K extends keyof FormDraft>(key: K, value: FormDraft[K]) => onChange({ ...draft, [key]: value });
  const value = (key: 'seed' | 'population' | 'generations' | 'episodeSeconds' | 'hidden' | 'customSkeleton' | 'servoGain' | 'clockHz' | 'startsCount' | 'startsTrial') => (e: ChangeEvent<HTMLInputElement | HTMLTextAreaElement>) =>
    set(key, e.currentTarget.value);
  const uploadId = useId();
  const [customView, setCustomView] = useState<'draw' | 'json'>('draw');
  const [editorOpen, setEditorOpen] = useState(false);
  const setCustomSkeleton = (text: string) => onChange({ ...draft, customSkeleton: text });

  const chooseSkeleton = (choice: string) => {
    if (choice === CUSTOM && draft.customSkeleton.trim() === '') {
      onChange({ ...draft, skeleton: CUSTOM, customSkeleton: skeletonTemplate(draft.skeleton) });
    } else set('skeleton', choice);
  };

  const upload = async (e: ChangeEvent<HTMLInputElement>) => {
    const input = e.currentTarget;
    const file = input.files?.[0];
    if (!file) return;
    const content = await file.text();
    input.value = '';
    let pretty = content;
    try {
      pretty = JSON.stringify(JSON.parse(content), null, 2);
    } catch {
      // Keep the text as it is: the field shows the JSON error.
    }
    onChange({ ...draft, skeleton: CUSTOM, customSkeleton: pretty });
  };

  const optimizers = optimizerChoices();
  const selectedOptimizer = optimizers.find((o) => o.id === draft.optimizer);
  const params = optimizerParams(draft.optimizer);
  const setParam = (name: string, typed: string) => set('params', { ...draft.params, [name]: typed });
  const spec = useMemo(() => draftSkeleton(draft.skeleton, draft.customSkeleton, parseSkeletonSpec), [draft.skeleton, draft.customSkeleton]);

  return (
    <form className="config-form" aria-label="Experiment configuration" onSubmit={(e) => e.preventDefault()} noValidate>
      <StartFrom version={draft.version} disabled={disabled} onPick={(preset) => onChange(presetDraft(preset))} />

      <fieldset disabled={disabled}>
        <legend>Character</legend>
        <Field label="Skeleton" field="skeleton" errors={errors}>
          {(p) => (
            <select {...p} value={draft.skeleton} onChange={(e) => chooseSkeleton(e.currentTarget.value)}>
              {BUILT_IN_SKELETONS.map((id) => (
                <option key={id} value={id}>
                  {id}
                </option>
              ))}
              <option value={CUSTOM}>Custom…</option>
            </select>
          )}
        </Field>
        {draft.skeleton === CUSTOM ? (
          <>
            <div className="toolbar custom-view" role="radiogroup" aria-label="Edit the skeleton as">
              <button type="button" role="radio" aria-checked={customView === 'draw'} className={customView === 'draw' ? 'selected' : ''} onClick={() => setCustomView('draw')}>
                Draw
              </button>
              <button type="button" role="radio" aria-checked={customView === 'json'} className={customView === 'json' ? 'selected' : ''} onClick={() => setCustomView('json')}>
                JSON
              </button>
            </div>
            {customView === 'draw' ? (
              <div className="field wide">
                <button type="button" className="primary" onClick={() => setEditorOpen(true)}>
                  Open the skeleton editor
                </button>
                <span className="hint">{skeletonInWords(spec, errors.customSkeleton)}</span>
                {editorOpen ? (
                  <Suspense fallback={<p className="hint">Loading the skeleton editor…</p>}>
                    <SkeletonEditor specText={draft.customSkeleton} onSpecText={setCustomSkeleton} onClose={() => setEditorOpen(false)} />
                  </Suspense>
                ) : null}
              </div>
            ) : (
              <>
                <Field label="Custom skeleton JSON" field="customSkeleton" errors={errors} className="wide" hint="A SkeletonSpec: bodies, joints, pelvis, feet, pelvisMinHeight.">
                  {(p) => <textarea {...p} rows={10} spellCheck={false} value={draft.customSkeleton} onChange={value('customSkeleton')} />}
                </Field>
                <div className="field file-field">
                  <label htmlFor={uploadId} className="button">
                    Upload skeleton JSON
                  </label>
                  <input id={uploadId} type="file" accept="application/json,.json" className="file-input" onChange={(e) => void upload(e)} />
                </div>
              </>
            )}
          </>
        ) : null}
        <Field
          label="Observation"
          field="observation"
          errors={errors}
          hint="paper: 4 per body + time; extended adds angles and contacts; gait: joint angles, foot places and a clock, centred on the spawn pose"
        >
          {(p) => (
            <select {...p} value={draft.observation} onChange={(e) => set('observation', e.currentTarget.value)}>
              {OBSERVATIONS.map((o) => (
                <option key={o} value={o}>
                  {o}
                </option>
              ))}
            </select>
          )}
        </Field>
        <Field label="Hidden layers" field="hidden" errors={errors} hint="units per hidden layer, e.g. 30,30,30; blank for none (a linear network)">
          {(p) => <input {...p} type="text" inputMode="numeric" autoComplete="off" value={draft.hidden} onChange={value('hidden')} />}
        </Field>
      </fieldset>

      <fieldset disabled={disabled}>
        <legend>Control</legend>
        <Field
          label="Actuation"
          field="actuation"
          errors={errors}
          hint="torque: the paper's raw joint torques; servo: outputs are target angles held by joint motors"
        >
          {(p) => (
            <select {...p} value={draft.actuation} onChange={(e) => set('actuation', e.currentTarget.value)}>
              {ACTUATION_CHOICES.map((a) => (
                <option key={a} value={a}>
                  {a}
                </option>
              ))}
              {/* A loaded file's unknown value stays visible, so its error has something to point at. */}
              {!(ACTUATION_CHOICES as readonly string[]).includes(draft.actuation) ? <option value={draft.actuation}>{draft.actuation}</option> : null}
            </select>
          )}
        </Field>
        <Field label="Servo gain" field="servoGain" errors={errors} hint="motor speed per radian of error (1/s), servo actuation only; more than 0, at most 100">
          {(p) => <input {...p} type="number" step="any" max="100" value={draft.servoGain} onChange={value('servoGain')} />}
        </Field>
        <Field label="Clock (Hz)" field="clockHz" errors={errors} hint="the rhythm the gait observation gives the network (its sin and cos), gait observation only; more than 0, at most 10">
          {(p) => <input {...p} type="number" step="any" max="10" value={draft.clockHz} onChange={value('clockHz')} />}
        </Field>
        <Field label="Clock speed" field="clock" errors={errors} hint="fixed: the clock runs at its rate; adaptive: the network's extra output sets its speed, from half to one and a half times the rate">
          {(p) => (
            <select {...p} value={draft.clock} onChange={(e) => set('clock', e.currentTarget.value)}>
              <option value="">fixed (not set)</option>
              {CLOCK_CHOICES.map((c) => (
                <option key={c} value={c}>
                  {c}
                </option>
              ))}
            </select>
          )}
        </Field>
        <Field label="Symmetric network" field="symmetric" errors={errors} hint="search only networks that are their own mirror image: the legs do alike half a cycle apart, in about half the dimensions">
          {(p) => (
            <select {...p} value={draft.symmetric} onChange={(e) => set('symmetric', e.currentTarget.value as FormDraft['symmetric'])}>
              <option value="">no (not set)</option>
              <option value="yes">yes</option>
              <option value="no">no</option>
            </select>
          )}
        </Field>
      </fieldset>

      <fieldset disabled={disabled}>
        <legend>Fitness</legend>
        <Field label="Fitness preset" field="fitnessPreset" errors={errors}>
          {(p) => (
            <select {...p} value={draft.fitnessPreset} onChange={(e) => set('fitnessPreset', e.currentTarget.value)}>
              {PRESETS.map((preset) => (
                <option key={preset} value={preset}>
                  {preset}
                </option>
              ))}
            </select>
          )}
        </Field>
        <Field label="Terminate on fall" field="terminate" errors={errors}>
          {(p) => (
            <select {...p} value={draft.terminate} onChange={(e) => set('terminate', e.currentTarget.value as FormDraft['terminate'])}>
              <option value="">preset default</option>
              <option value="yes">yes</option>
              <option value="no">no</option>
            </select>
          )}
        </Field>
        <Field label="Terminate on non-foot contact" field="terminateOnContact" errors={errors} hint="end the episode when a body other than the feet touches the ground">
          {(p) => (
            <select {...p} value={draft.terminateOnContact} onChange={(e) => set('terminateOnContact', e.currentTarget.value as FormDraft['terminateOnContact'])}>
              <option value="">preset default</option>
              <option value="yes">yes</option>
              <option value="no">no</option>
            </select>
          )}
        </Field>
        <div className="weights">
          {TERMS.map((term) => (
            <Field key={term} label={`Weight ${term}`} field={`weight.${term}`} errors={errors} hint={`blank: preset (${presetWeight(draft.fitnessPreset, term)})`}>
              {(p) => (
                <input
                  {...p}
                  type="number"
                  step="any"
                  placeholder={String(presetWeight(draft.fitnessPreset, term))}
                  value={draft.weights[term]}
                  onChange={(e) => set('weights', { ...draft.weights, [term]: e.currentTarget.value })}
                />
              )}
            </Field>
          ))}
        </div>
        {crowdCritic ? (
          <CrowdCriticControl
            source={crowdCritic.source}
            refreshing={crowdCritic.refreshing}
            onRefresh={crowdCritic.refresh}
            draft={draft}
            errors={errors}
            onChange={onChange}
          />
        ) : (
          <p className="hint">
            Naturalness critic:{' '}
            {draft.critic === undefined ? 'none (a non-zero naturalness weight needs a config that carries a trained critic)' : 'carried by the loaded configuration'}
          </p>
        )}
      </fieldset>

      <fieldset disabled={disabled} className="scenarios">
        <legend>Scenarios</legend>
        <ScenariosEditor draft={draft} errors={errors} onChange={onChange} spec={spec} />
      </fieldset>

      <fieldset disabled={disabled}>
        <legend>Evolution</legend>
        <Field
          label="Optimizer"
          field="optimizer"
          errors={errors}
          hint={selectedOptimizer?.reference ?? `"${draft.optimizer}" is not a registered optimiser: pick one of the list`}
        >
          {(p) => (
            <select {...p} value={draft.optimizer} onChange={(e) => onChange(withOptimizer(draft, e.currentTarget.value))}>
              {optimizers.map((o) => (
                <option key={o.id} value={o.id}>
                  {o.label === o.id ? o.id : `${o.label} (${o.id})`}
                </option>
              ))}
              {!selectedOptimizer ? <option value={draft.optimizer}>{draft.optimizer}</option> : null}
            </select>
          )}
        </Field>
        {params.map((param) => (
          <Field key={param.name} label={param.label} field={`param.${param.name}`} errors={errors} {...(param.hint ? { hint: param.hint } : {})}>
            {(p) => <ParamControl control={p} param={param} value={draft.params[param.name] ?? ''} onChange={(typed) => setParam(param.name, typed)} />}
          </Field>
        ))}
        <Field label="Starts" field="startsCount" errors={errors} hint="independent searches, each from a generation 0 of its own, tried in turn; the best goes on (1 to 8; blank: the version's default)">
          {(p) => <input {...p} type="number" step="1" min="1" max="8" value={draft.startsCount} onChange={value('startsCount')} />}
        </Field>
        <Field label="Trial length" field="startsTrial" errors={errors} hint="generations each start is tried before the best one has the rest of the run">
          {(p) => <input {...p} type="number" step="1" min="1" value={draft.startsTrial} onChange={value('startsTrial')} />}
        </Field>
      </fieldset>

      <fieldset disabled={disabled}>
        <legend>Run</legend>
        <Field label="Noise" field="noise" errors={errors} hint="the optimiser's random numbers: builtin is Math.random (not reproducible)">
          {(p) => (
            <select {...p} value={draft.noise} onChange={(e) => set('noise', e.currentTarget.value)}>
              {NOISES.map((n) => (
                <option key={n} value={n}>
                  {n}
                </option>
              ))}
            </select>
          )}
        </Field>
        <Field label="Seed" field="seed" errors={errors}>
          {(p) => <input {...p} type="number" step="1" min="0" value={draft.seed} onChange={value('seed')} />}
        </Field>
        <Field label="Population" field="population" errors={errors}>
          {(p) => <input {...p} type="number" step="1" min="4" value={draft.population} onChange={value('population')} />}
        </Field>
        <Field label="Generations" field="generations" errors={errors}>
          {(p) => <input {...p} type="number" step="1" min="1" value={draft.generations} onChange={value('generations')} />}
        </Field>
        <Field label="Episode seconds" field="episodeSeconds" errors={errors}>
          {(p) => <input {...p} type="number" step="any" min="0" max="60" value={draft.episodeSeconds} onChange={value('episodeSeconds')} />}
        </Field>
        <div className={`field initial-population${errors.initialPopulation ? ' invalid' : ''}`}>
          <p>
            Initial population: {draft.initialPopulation.length === 0 ? 'random' : `${draft.initialPopulation.length} seeded genome${draft.initialPopulation.length === 1 ? '' : 's'}, then random`}
          </p>
          {draft.initialPopulation.length > 0 ? (
            <button type="button" onClick={() => set('initialPopulation', [])}>
              Clear initial population
            </button>
          ) : null}
          {errors.initialPopulation ? (
            <p className="field-error" role="alert">
              {errors.initialPopulation.map((m, i) => (
                <span key={i}>{m}</span>
              ))}
            </p>
          ) : null}
        </div>
      </fieldset>
      {errors.form ? (
        <p className="field-error" role="alert">
          {errors.form.join('; ')}
        </p>
      ) : null}
    </form>
  );
});
