import type { Db } from '../db/open.js';

export interface RaterRow {
  id: string;
  created_at: number;
  simulated: number;
  display_name: string | null;
  banned: number;
  reliability: number | null;
  down_weighted: number;
}

/** A rater as the leaderboards read them. */
export interface RaterBoardRow {
  id: string;
  display_name: string | null;
  /** Counted votes that side with the reliability-weighted class of their solution. */
  useful: number;
  votes: number;
}

export interface ContributorBoardRow {
  id: string;
  display_name: string | null;
  solutions: number;
  rated: number;
  good: number;
  best_score: number;
}

export class RatersRepository {
  private readonly insertStmt;
  private readonly byHashStmt;
  private readonly countStmt;
  private readonly getStmt;
  private readonly bannedStmt;
  private readonly setNameStmt;
  private readonly setBannedStmt;
  private readonly setFitStmt;
  private readonly clearFitStmt;
  private readonly bannedIdsStmt;
  private readonly topRatersStmt;
  private readonly topContributorsStmt;
  private readonly publishedStmt;

  constructor(db: Db) {
    this.insertStmt = db.prepare<[string, Buffer, number, number]>('INSERT INTO raters (id, token_hash, created_at, simulated) VALUES (?, ?, ?, ?)');
    this.byHashStmt = db.prepare<[Buffer], string>('SELECT id FROM raters WHERE token_hash = ?').pluck();
    this.countStmt = db.prepare<[], number>('SELECT count(*) FROM raters').pluck();
    this.getStmt = db.prepare<[string], RaterRow>(
      'SELECT id, created_at, simulated, display_name, banned, reliability, down_weighted FROM raters WHERE id = ?',
    );
    this.bannedStmt = db.prepare<[string], number>('SELECT banned FROM raters WHERE id = ?').pluck();
    this.setNameStmt = db.prepare<[string | null, string]>('UPDATE raters SET display_name = ? WHERE id = ?');
    this.setBannedStmt = db.prepare<[number, string]>('UPDATE raters SET banned = ? WHERE id = ?');
    this.setFitStmt = db.prepare<[number, number, string, number, number]>(
      'UPDATE raters SET reliability = ?, down_weighted = ? WHERE id = ? AND (reliability IS NOT ? OR down_weighted IS NOT ?)',
    );
    this.clearFitStmt = db.prepare<[]>('UPDATE raters SET reliability = NULL, down_weighted = banned');
    this.bannedIdsStmt = db.prepare<[], string>('SELECT id FROM raters WHERE banned = 1').pluck();
    this.topRatersStmt = db.prepare<[number], RaterBoardRow>(
      `SELECT r.id, r.display_name,
              sum(s.weighted IS NOT NULL AND v.value = (s.weighted >= 0.5)) AS useful, count(*) AS votes
       FROM ratings v JOIN raters r ON r.id = v.rater_id JOIN solutions s ON s.id = v.solution_id
       WHERE v.gold = 0 AND r.banned = 0 AND r.down_weighted = 0
       GROUP BY r.id HAVING useful > 0
       ORDER BY useful DESC, votes DESC, r.id LIMIT ?`,
    );
    this.topContributorsStmt = db.prepare<[number], ContributorBoardRow>(
      `SELECT r.id, r.display_name, count(*) AS solutions, sum(s.vote_count > 0) AS rated,
              sum(s.vote_count > 0 AND 2 * s.vote_sum >= s.vote_count) AS good, max(s.wilson_lower) AS best_score
       FROM solutions s JOIN raters r ON r.id = s.contributor_id
       WHERE s.hidden = 0 AND s.gold IS NULL AND r.banned = 0
       GROUP BY r.id HAVING rated > 0
       ORDER BY best_score DESC, good DESC, r.id LIMIT ?`,
    );
    this.publishedStmt = db.prepare<[string], number>('SELECT count(*) FROM solutions WHERE contributor_id = ?').pluck();
  }

  insert(id: string, tokenHash: Buffer, createdAt: number, simulated = false): void {
    this.insertStmt.run(id, tokenHash, createdAt, simulated ? 1 : 0);
  }

  idByTokenHash(tokenHash: Buffer): string | undefined {
    return this.byHashStmt.get(tokenHash);
  }

  count(): number {
    return this.countStmt.get()!;
  }

  get(id: string): RaterRow | undefined {
    return this.getStmt.get(id);
  }

  /** undefined for an unknown rater. */
  isBanned(id: string): boolean | undefined {
    const banned = this.bannedStmt.get(id);
    return banned === undefined ? undefined : banned === 1;
  }

  setDisplayName(id: string, name: string | null): void {
    this.setNameStmt.run(name, id);
  }

  setBanned(id: string, banned: boolean): void {
    this.setBannedStmt.run(banned ? 1 : 0, id);
  }

  /** A fit's result for one rater (only a changed row is written). */
  setFit(id: string, reliability: number, downWeighted: boolean): void {
    const flag = downWeighted ? 1 : 0;
    this.setFitStmt.run(reliability, flag, id, reliability, flag);
  }

  /** Before a fit with no votes at all: nobody has a reliability. */
  clearFit(): void {
    this.clearFitStmt.run();
  }

  bannedIds(): Set<string> {
    return new Set(this.bannedIdsStmt.all());
  }

  topRaters(limit: number): RaterBoardRow[] {
    return this.topRatersStmt.all(limit);
  }

  topContributors(limit: number): ContributorBoardRow[] {
    return this.topContributorsStmt.all(limit);
  }

  published(id: string): number {
    return this.publishedStmt.get(id)!;
  }
}
