import type { AdminLogEntry, GoldLabel } from '@crowdanim/core/schema';
import type { Logger } from 'pino';
import { voteStanding } from '../domain/wilson.js';
import { notFound } from '../errors.js';
import type { AdminVia } from '../repositories/admin-log.js';
import type { Repositories } from '../repositories/index.js';
import type { ReliabilityService } from './reliability.js';

export type { AdminLogEntry, GoldLabel };

/**
 * What an operator may do (HTTP behind CROWDANIM_ADMIN_TOKEN, or
 * `pnpm admin` on the database): mark gold checks, hide solutions, ban
 * raters. Each action changes its rows and writes its admin_log entry in one
 * transaction, and is logged; nothing is deleted.
 */
export class AdminService {
  constructor(
    private readonly repos: Repositories,
    private readonly reliability: ReliabilityService,
    private readonly now: () => number,
    private readonly logger?: Logger,
    /** Called after a ban changes (the rater service's in-memory ban list). */
    private readonly onBanChange: () => void = () => {},
  ) {}

  /**
   * Marks a solution known-good or known-poor (a gold check), or unmarks it
   * (null). Its existing votes become gold votes (or counted ones again) and
   * its aggregates are recounted from the ratings table.
   */
  setGold(solutionId: number, label: GoldLabel | null, via: AdminVia): AdminLogEntry {
    const { solutions, ratings } = this.repos;
    return this.act(via, 'gold', `solution:${solutionId}`, { label }, () => {
      if (!solutions.exists(solutionId)) throw notFound(`no solution ${solutionId}`);
      solutions.setGold(solutionId, label === null ? null : label === 'good' ? 1 : 0);
      ratings.setGoldForSolution(solutionId, label !== null);
      const { counted, gold } = ratings.sumsForSolution(solutionId);
      solutions.setAggregates(solutionId, counted, gold, voteStanding(counted.sum, counted.count));
    });
  }

  /** Hides a solution from the gallery and the rating queue (or shows it again). */
  setHidden(solutionId: number, hidden: boolean, via: AdminVia): AdminLogEntry {
    return this.act(via, hidden ? 'hide' : 'unhide', `solution:${solutionId}`, {}, () => {
      if (!this.repos.solutions.exists(solutionId)) throw notFound(`no solution ${solutionId}`);
      this.repos.solutions.setHidden(solutionId, hidden);
    });
  }

  /** A banned rater can no longer rate or publish; their votes stay, with no weight in the weighted estimate. */
  setBanned(raterId: string, banned: boolean, via: AdminVia): AdminLogEntry {
    const entry = this.act(via, banned ? 'ban' : 'unban', `rater:${raterId}`, {}, () => {
      if (this.repos.raters.isBanned(raterId) === undefined) throw notFound(`no rater ${raterId}`);
      this.repos.raters.setBanned(raterId, banned);
    });
    this.onBanChange();
    return entry;
  }

  log(limit: number): AdminLogEntry[] {
    return this.repos.adminLog.recent(limit).map((row) => ({
      id: row.id,
      at: new Date(row.at).toISOString(),
      via: row.via,
      action: row.action,
      target: row.target,
      detail: JSON.parse(row.detail) as Record<string, unknown>,
    }));
  }

  private act(via: AdminVia, action: string, target: string, detail: Record<string, unknown>, change: () => void): AdminLogEntry {
    const at = this.now();
    const id = this.repos.db.transaction(() => {
      change();
      return this.repos.adminLog.insert(at, via, action, target, detail);
    }).immediate();
    this.reliability.markStale();
    this.logger?.info({ admin: { action, target, via, ...detail } }, `admin ${action} ${target}`);
    return { id, at: new Date(at).toISOString(), via, action, target, detail };
  }
}
