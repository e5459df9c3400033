import { DEFAULT_NATURALNESS_WEIGHT, parseExperimentConfig } from '@crowdanim/core/schema';
import { render, screen, waitFor } from '@testing-library/react';
import userEvent from '@testing-library/user-event';
import { useState } from 'react';
import { describe, expect, it, vi } from 'vitest';
import { criticModel, criticReport, criticStatus, fakeFetch, type FakeResponse } from '../../test/fixtures';
import { ConfigForm } from './ConfigForm';
import { useCrowdCritic } from './crowd-critic';
import { defaultDraft, draftFromConfig, evaluateDraft, type Evaluated, type FormDraft } from './form-model';

/** The form as the studio uses it: a draft in state, evaluated on every change, and the crowd's critic fetched on mount. */
function Harness({ initial = defaultDraft(), onEvaluated }: { initial?: FormDraft; onEvaluated(e: Evaluated): void }) {
  const [draft, setDraft] = useState(initial);
  const crowdCritic = useCrowdCritic();
  const evaluated = evaluateDraft(draft);
  onEvaluated(evaluated);
  return <ConfigForm draft={draft} errors={evaluated.errors} onChange={setDraft} crowdCritic={crowdCritic} />;
}

/** A server whose critic answers can change between requests. */
function serve(initial: { status: FakeResponse; critic: FakeResponse }) {
  const answers = { ...initial };
  const fake = fakeFetch(({ method, path }) => {
    if (method !== 'GET') return undefined;
    if (path === '/api/critic/status') return answers.status;
    if (path === '/api/critic') return answers.critic;
    return undefined;
  });
  vi.stubGlobal('fetch', vi.fn(fake.fetch));
  return { answers, requests: fake.requests };
}

const noCritic: FakeResponse = { status: 404, body: { error: { code: 'not_found', message: 'no critic has been trained yet' } } };

function setup(initial?: FormDraft) {
  let last: Evaluated | undefined;
  render(<Harness {...(initial ? { initial } : {})} onEvaluated={(e) => (last = e)} />);
  return { user: userEvent.setup(), last: () => last! };
}

const summary = () => screen.getByRole('status', { name: 'Crowd critic' });
const box = () => screen.getByRole('checkbox', { name: "Use the crowd's critic" }) as HTMLInputElement;
const weight = () => screen.getByRole('spinbutton', { name: 'Critic weight' }) as HTMLInputElement;
const hintWith = (text: string) => screen.getByText((_, el) => el?.tagName === 'P' && (el.textContent ?? '').startsWith(text));

describe('Naturalness from the crowd', () => {
  it("shows the server's critic, and the box puts its model and the weight into the config and takes both out again", async () => {
    const report = criticReport(3);
    const server = serve({ status: { status: 200, body: criticStatus(report) }, critic: { status: 200, body: report } });
    const { user, last } = setup();
    await waitFor(() => expect(summary().textContent).toMatch(/^Critic #3/));
    expect(summary().textContent).toBe(
      'Critic #3 (critic-3): held-out AUC 0.85, accuracy 78% (5 folds), from 240 ratings of 31 solutions; trained 4 minutes ago. It retrains by itself after 57 more new ratings.',
    );
    expect(server.requests.map((r) => r.path)).toEqual(['/api/critic/status', '/api/critic']);
    expect(box().checked).toBe(false);
    expect(box().disabled).toBe(false);
    expect(weight().value).toBe(String(DEFAULT_NATURALNESS_WEIGHT));
    expect(last().config?.fitness.critic).toBeUndefined();

    await user.click(box());
    expect(box().checked).toBe(true);
    const config = last().config!;
    expect(config.fitness.critic).toEqual(report.model);
    expect(config.fitness.weights.naturalness).toBe(DEFAULT_NATURALNESS_WEIGHT);
    // What the run and the server get: the critic by id and content.
    expect(parseExperimentConfig(last().input)).toEqual(config);
    expect(screen.getByRole('spinbutton', { name: 'Weight naturalness' })).toHaveProperty('value', String(DEFAULT_NATURALNESS_WEIGHT));
    expect(hintWith('Naturalness critic:').textContent).toContain('critic-3 from the crowd');

    // While on, the weight is the config's naturalness weight.
    await user.clear(weight());
    await user.type(weight(), '0.8');
    expect(last().config?.fitness.weights.naturalness).toBe(0.8);
    await user.clear(weight());
    await user.type(weight(), '0.75');

    await user.click(box());
    expect(box().checked).toBe(false);
    expect(last().config?.fitness.critic).toBeUndefined();
    expect(last().config?.fitness.weights.naturalness).toBeUndefined();
    expect(last().input.fitness).not.toHaveProperty('critic');
    expect(screen.getByRole('spinbutton', { name: 'Weight naturalness' })).toHaveProperty('value', '');
    // The weight typed is kept for the next time the box is ticked.
    expect(weight().value).toBe('0.75');
    await user.click(box());
    expect(last().config?.fitness.weights.naturalness).toBe(0.75);
  });

  it('without a critic the box is disabled and says what is still needed; Refresh picks up the one the server trained', async () => {
    const server = serve({ status: { status: 200, body: criticStatus(null) }, critic: noCritic });
    const { user, last } = setup();
    await waitFor(() => expect(summary().textContent).toMatch(/^No critic yet/));
    expect(summary().textContent).toBe('No critic yet: 12 more solutions need 3 votes each; the server trains one by itself after 200 new ratings (150 to go).');
    expect(box().disabled).toBe(true);
    expect(weight().disabled).toBe(true);
    // The box's description is the reason.
    expect(document.getElementById(box().getAttribute('aria-describedby')!)).toBe(summary());
    // No status critic: no GET /api/critic.
    expect(server.requests.map((r) => r.path)).toEqual(['/api/critic/status']);

    const report = criticReport(1, 20_000);
    server.answers.status = { status: 200, body: criticStatus(report) };
    server.answers.critic = { status: 200, body: report };
    await user.click(screen.getByRole('button', { name: 'Refresh' }));
    await waitFor(() => expect(summary().textContent).toMatch(/^Critic #1 \(critic-1\).*trained 20 seconds ago\./));
    expect(box().disabled).toBe(false);
    await user.click(box());
    expect(last().config?.fitness.critic?.id).toBe('critic-1');
  });

  it('says when the server is training, when training is off, and when the last attempt was rejected', async () => {
    const server = serve({ status: { status: 200, body: criticStatus(null, { running: true }) }, critic: noCritic });
    const { user } = setup();
    await waitFor(() => expect(summary().textContent).toBe('No critic yet: the server is training one now.'));
    server.answers.status = {
      status: 200,
      body: {
        ...criticStatus(null, { enabled: false, solutionsNeeded: 0, labelledSolutions: 31, ratingsNeeded: 0 }),
        lastTraining: {
          id: 2,
          trigger: 'admin',
          startedAt: new Date().toISOString(),
          finishedAt: new Date().toISOString(),
          outcome: 'rejected',
          reason: 'the crowd gave one class only',
          criticId: null,
          auc: null,
          accuracy: null,
          solutions: 31,
          ratings: 120,
        },
      },
    };
    await user.click(screen.getByRole('button', { name: 'Refresh' }));
    await waitFor(() =>
      expect(summary().textContent).toBe(
        'No critic yet: 31 solutions have 3 votes or more; automatic training is off on this server (an admin can start one). The last training was rejected: the crowd gave one class only.',
      ),
    );
  });

  it('a loaded config that carries a critic keeps it, and ticking the box swaps in the crowd\'s', async () => {
    const report = criticReport(4);
    serve({ status: { status: 200, body: criticStatus(report) }, critic: { status: 200, body: report } });
    const own = criticModel('critic-2');
    const { user, last } = setup(draftFromConfig({ fitness: { critic: own, weights: { naturalness: 1 } } }));
    await waitFor(() => expect(summary().textContent).toMatch(/^Critic #4/));
    expect(box().checked).toBe(false);
    expect(hintWith('Naturalness critic:').textContent).toBe(
      "Naturalness critic: critic-2, carried by the loaded configuration (the server's newest is critic-4: tick “Use the crowd's critic” to use it instead)",
    );
    expect(last().config?.fitness.critic).toEqual(own);
    expect(last().config?.fitness.weights.naturalness).toBe(1);

    await user.click(box());
    expect(last().config?.fitness.critic).toEqual(report.model);
    expect(last().config?.fitness.weights.naturalness).toBe(DEFAULT_NATURALNESS_WEIGHT);
  });

  it("a config that already holds the crowd's critic (restored after a reload) shows the box ticked", async () => {
    const report = criticReport(5);
    serve({ status: { status: 200, body: criticStatus(report) }, critic: { status: 200, body: report } });
    const restored = parseExperimentConfig({ fitness: { critic: report.model, weights: { naturalness: 0.5 } } });
    setup(draftFromConfig(JSON.parse(JSON.stringify(restored))));
    await waitFor(() => expect(box().checked).toBe(true));
    expect(weight().value).toBe('0.5');
  });

  it("marks the weight invalid with the config's error while the box is on", async () => {
    const report = criticReport(5);
    serve({ status: { status: 200, body: criticStatus(report) }, critic: { status: 200, body: report } });
    const { last } = setup(draftFromConfig({ fitness: { critic: report.model, weights: { naturalness: 'lots' } } }));
    await waitFor(() => expect(box().checked).toBe(true));
    expect(weight().getAttribute('aria-invalid')).toBe('true');
    expect(document.getElementById(weight().getAttribute('aria-describedby')!)?.textContent).toBe('must be a number');
    expect(last().config).toBeNull();
  });

  it('says so when the server cannot be asked or answers outside the contract', async () => {
    const server = serve({ status: { status: 503, body: { error: { code: 'unavailable', message: 'shutting down' } } }, critic: noCritic });
    const { user } = setup();
    await waitFor(() => expect(summary().textContent).toBe('Could not ask the server for its critic: unavailable: shutting down'));
    expect(box().disabled).toBe(true);

    const broken = { ...criticReport(3), model: { ...criticModel(), weights: 'AAAA' } };
    server.answers.status = { status: 200, body: criticStatus(broken) };
    server.answers.critic = { status: 200, body: broken };
    await user.click(screen.getByRole('button', { name: 'Refresh' }));
    await waitFor(() => expect(summary().textContent).toMatch(/^Could not ask the server for its critic: bad_response: GET \/api\/critic .*model\.weights/));
    expect(box().disabled).toBe(true);
  });
});
