import type { AdminLogEntry, GoldLabel } from '@crowdanim/core/schema';
import type { Logger } from 'pino';
import type { AdminVia } from '../repositories/admin-log.js';
import type { AdminChange, Store } from '../repositories/store.js';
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
    private readonly repos: Store,
    private readonly reliability: ReliabilityService,
    private readonly now: () => number,
    private readonly logger?: Logger,
    /** Called after a ban changes (the rater service's in-memory ban list). */
    private readonly onBanChange: () => Promise<void> = () => Promise.resolve(),
  ) {}

  /**
   * Marks a solution known-good or known-poor (a gold check), or unmarks it
   * (null). Its existing votes become gold votes (or counted ones again) and
   * its aggregates are recounted from the ratings table.
   */
  setGold(solutionId: number, label: GoldLabel | null, via: AdminVia): Promise<AdminLogEntry> {
    return this.act(via, 'gold', `solution:${solutionId}`, { label }, { kind: 'gold', solutionId, gold: label === null ? null : label === 'good' ? 1 : 0 });
  }

  /** Hides a solution from the gallery and the rating queue (or shows it again). */
  setHidden(solutionId: number, hidden: boolean, via: AdminVia): Promise<AdminLogEntry> {
    return this.act(via, hidden ? 'hide' : 'unhide', `solution:${solutionId}`, {}, { kind: 'hidden', solutionId, hidden });
  }

  /** A banned rater can no longer rate or publish; their votes stay, with no weight in the weighted estimate. */
  async setBanned(raterId: string, banned: boolean, via: AdminVia): Promise<AdminLogEntry> {
    const entry = await this.act(via, banned ? 'ban' : 'unban', `rater:${raterId}`, {}, { kind: 'ban', raterId, banned });
    await this.onBanChange();
    return entry;
  }

  async log(limit: number): Promise<AdminLogEntry[]> {
    return (await this.repos.adminLog.recent(limit)).map((row) => ({
      id: row.id,
      at: new Date(row.at).toISOString(),
      via: row.via,
      action: row.action,
      target: row.target,
      detail: JSON.parse(row.detail) as Record<string, unknown>,
    }));
  }

  private async act(via: AdminVia, action: string, target: string, detail: Record<string, unknown>, change: AdminChange): Promise<AdminLogEntry> {
    const at = this.now();
    const id = await this.repos.adminAct(change, { at, via, action, target, detail });
    this.reliability.markStale();
    this.logger?.info({ admin: { action, target, via, ...detail } }, `admin ${action} ${target}`);
    return { id, at: new Date(at).toISOString(), via, action, target, detail };
  }
}
