import { useEffect, useId, useState, type FormEvent } from 'react';
import { ApiError, getOwnProfile, setDisplayName } from '../api/client';
import type { RaterProfile } from '../api/types';
import { Link } from '../router';
import { plural } from '../text/plural';

const percent = (value: number | null): string => (value === null ? '–' : `${Math.round(value * 100)}%`);

function describe(error: unknown): string {
  if (error instanceof ApiError) return error.summary;
  return error instanceof Error ? error.message : String(error);
}

/** The rater's own page: what they did, how it compares with the crowd, and their opt-in display name. */
export function RaterPage() {
  const [profile, setProfile] = useState<RaterProfile | null>(null);
  const [error, setError] = useState<string | null>(null);
  const [name, setName] = useState('');
  const [saving, setSaving] = useState(false);
  const [saved, setSaved] = useState<string | null>(null);
  const [nameError, setNameError] = useState<string | null>(null);
  const nameId = useId();
  const nameHelpId = useId();

  useEffect(() => {
    let live = true;
    getOwnProfile().then(
      (p) => {
        if (!live) return;
        setProfile(p);
        setName(p.displayName ?? '');
      },
      (e: unknown) => live && setError(describe(e)),
    );
    return () => {
      live = false;
    };
  }, []);

  const save = async (event: FormEvent, value: string | null) => {
    event.preventDefault();
    setSaving(true);
    setSaved(null);
    setNameError(null);
    try {
      const updated = await setDisplayName(value);
      setProfile(updated);
      setName(updated.displayName ?? '');
      setSaved(updated.displayName === null ? 'Display name removed: you appear as anonymous.' : `Saved: you appear as “${updated.displayName}”.`);
    } catch (e) {
      setNameError(describe(e));
    } finally {
      setSaving(false);
    }
  };

  if (error) {
    return (
      <section className="page">
        <h1>Your ratings</h1>
        <p className="error" role="alert">
          {error}
        </p>
      </section>
    );
  }
  if (!profile) {
    return (
      <section className="page">
        <h1>Your ratings</h1>
        <p role="status">Loading…</p>
      </section>
    );
  }
  return (
    <section className="page rater-page" aria-labelledby="rater-title">
      <h1 id="rater-title">Your ratings</h1>
      {profile.banned ? (
        <p className="notice notice-warning" role="note">
          This rater has been banned by an admin: it can no longer rate or publish.
        </p>
      ) : null}
      {profile.downWeighted && !profile.banned ? (
        <p className="notice notice-warning" role="note">
          Your recent votes disagree with the gold checks or the crowd, so they count less in the weighted estimate. They are kept and still count in
          the plain average.
        </p>
      ) : null}
      <dl className="facts" aria-label="Your figures">
        <dt>Votes</dt>
        <dd>{profile.votes}</dd>
        <dt>Streak</dt>
        <dd>
          {plural(profile.streak.current, 'day')} (best {profile.streak.best})
        </dd>
        <dt>Agreement with the crowd</dt>
        <dd>
          {percent(profile.agreement.rate)}
          {profile.agreement.compared > 0 ? ` of ${plural(profile.agreement.compared, 'vote')} on solutions others rated too` : ' (not enough shared votes yet)'}
        </dd>
        <dt>Gold accuracy</dt>
        <dd>
          {percent(profile.goldAccuracy)}
          {profile.goldVotes > 0 ? ` of ${plural(profile.goldVotes, 'check')}` : ' (no checks yet)'}
        </dd>
        <dt>Reliability</dt>
        <dd>{percent(profile.reliability)}</dd>
        <dt>Glitch flags</dt>
        <dd>{profile.glitchFlags}</dd>
        <dt>Published solutions</dt>
        <dd>{profile.published}</dd>
      </dl>
      <form className="name-form" onSubmit={(e) => void save(e, name.trim() === '' ? null : name)}>
        <label htmlFor={nameId}>Display name</label>
        <input
          id={nameId}
          value={name}
          maxLength={32}
          aria-describedby={nameHelpId}
          aria-invalid={nameError ? true : undefined}
          onChange={(e) => setName(e.currentTarget.value)}
        />
        <button type="submit" disabled={saving}>
          Save name
        </button>
        {profile.displayName !== null ? (
          <button type="button" disabled={saving} onClick={(e) => void save(e, null)}>
            Remove name
          </button>
        ) : null}
        <p id={nameHelpId} className="hint">
          Optional, shown on the <Link to="/leaderboards">leaderboards</Link>: 2 to 32 letters, digits, spaces and . _ -. Without one you appear as
          anonymous.
        </p>
        {nameError ? (
          <p className="error" role="alert">
            {nameError}
          </p>
        ) : null}
        {saved ? <p role="status">{saved}</p> : null}
      </form>
    </section>
  );
}
