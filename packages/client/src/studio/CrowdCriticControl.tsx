import { useEffect, useId, useState } from 'react';
import {
  CROWD_CRITIC_WEIGHT,
  criticFigures,
  criticIdOf,
  noCriticText,
  retrainText,
  sameCritic,
  withCrowdCritic,
  withoutCritic,
  type CrowdCriticSource,
} from './crowd-critic';
import type { FieldErrors, FormDraft } from './form-model';

export interface CrowdCriticControlProps {
  source: CrowdCriticSource;
  refreshing: boolean;
  onRefresh(): void;
  draft: FormDraft;
  errors: FieldErrors;
  onChange(draft: FormDraft): void;
}

/** Date.now() at each render, and a render every 30 s, so "trained 4 minutes ago" keeps up. */
function useNow(periodMs = 30_000): number {
  const [, setTick] = useState(0);
  useEffect(() => {
    const id = setInterval(() => setTick((t) => t + 1), periodMs);
    return () => clearInterval(id);
  }, [periodMs]);
  return Date.now();
}

/**
 * "Naturalness from the crowd": the server's newest critic, its figures,
 * and the checkbox that puts it (with the naturalness weight) into the
 * draft's fitness. Whether it is on is read from the draft itself (its
 * critic is this model, by id and content), so a restored or loaded config
 * shows the truth; a draft carrying another critic keeps it until the box is
 * ticked.
 */
export function CrowdCriticControl({ source, refreshing, onRefresh, draft, errors, onChange }: CrowdCriticControlProps) {
  const id = useId();
  const now = useNow();
  // The weight the box applies; while it is on, the draft's naturalness weight is the one shown and edited.
  const [weight, setWeight] = useState(CROWD_CRITIC_WEIGHT);
  const critic = source.phase === 'ready' ? source.critic : null;
  const on = critic !== null && sameCritic(draft.critic, critic.model);
  const shownWeight = on ? draft.weights.naturalness : weight;
  const weightErrors = on ? errors['weight.naturalness'] : undefined;

  const toggle = (checked: boolean) => {
    if (!critic) return;
    if (checked) onChange(withCrowdCritic(draft, critic.model, weight));
    else {
      if (draft.weights.naturalness.trim() !== '') setWeight(draft.weights.naturalness);
      onChange(withoutCritic(draft));
    }
  };
  const changeWeight = (typed: string) => {
    setWeight(typed);
    if (on) onChange({ ...draft, weights: { ...draft.weights, naturalness: typed } });
  };

  let summary: string;
  if (source.phase === 'loading') summary = 'Asking the server for its critic…';
  else if (source.phase === 'failed') summary = `Could not ask the server for its critic: ${source.message}`;
  else if (source.critic) summary = `${criticFigures(source.critic, now)} ${retrainText(source.status.retrain)}`;
  else summary = noCriticText(source.status);

  const carriedId = criticIdOf(draft.critic);
  let line: string;
  if (draft.critic === undefined) line = 'none (a non-zero naturalness weight needs a config that carries a trained critic)';
  else if (on) line = `${critic.model.id} from the crowd, in the run's config by id and content (the server re-simulates with it exactly)`;
  else {
    line = `${carriedId ?? 'a critic'}, carried by the loaded configuration`;
    if (critic) line += ` (the server's newest is ${critic.model.id}: tick “Use the crowd's critic” to use it instead)`;
  }

  return (
    <section className="crowd-critic" aria-labelledby={`${id}-title`}>
      <h3 id={`${id}-title`}>Naturalness from the crowd</h3>
      <p className="crowd-critic-summary" role="status" aria-label="Crowd critic" id={`${id}-summary`}>
        {summary}
      </p>
      <div className="crowd-critic-controls">
        <label className="checkbox">
          <input type="checkbox" checked={on} disabled={!critic} aria-describedby={`${id}-summary`} onChange={(e) => toggle(e.currentTarget.checked)} />
          Use the crowd&apos;s critic
        </label>
        <span className="critic-weight-field">
          <label htmlFor={`${id}-weight`}>Critic weight</label>
          <input
            id={`${id}-weight`}
            type="number"
            step="any"
            className="critic-weight"
            value={shownWeight}
            disabled={!critic}
            aria-describedby={weightErrors ? `${id}-weight-error` : `${id}-weight-hint`}
            {...(weightErrors ? { 'aria-invalid': true as const } : {})}
            onChange={(e) => changeWeight(e.currentTarget.value)}
          />
        </span>
        <button type="button" onClick={onRefresh} disabled={refreshing} aria-busy={refreshing}>
          Refresh
        </button>
      </div>
      {weightErrors ? (
        <p className="field-error" id={`${id}-weight-error`}>
          {weightErrors.join('; ')}
        </p>
      ) : (
        <p className="hint" id={`${id}-weight-hint`}>
          the naturalness weight the critic gets (also the Weight naturalness field); {CROWD_CRITIC_WEIGHT} by default
        </p>
      )}
      <p className="hint">
        Naturalness critic: {line}
      </p>
    </section>
  );
}
