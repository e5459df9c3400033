import { useEffect, useState } from 'react';
import { ApiError, getLeaderboards } from '../api/client';
import type { LeaderboardName } from '@crowdanim/core/schema';
import type { Leaderboards } from '../api/types';
import { Link } from '../router';

/** The rank and the name (text only), "(you)" on the caller's row. */
function RankCells({ row }: { row: LeaderboardName }) {
  return (
    <>
      <td>{row.rank}</td>
      <td>
        {row.name}
        {row.you ? ' (you)' : ''}
      </td>
    </>
  );
}

/** Top contributors (by the fair ranking of their solutions) and top raters (by useful votes). Names are text only. */
export function LeaderboardsPage() {
  const [boards, setBoards] = useState<Leaderboards | null>(null);
  const [error, setError] = useState<string | null>(null);

  useEffect(() => {
    const controller = new AbortController();
    getLeaderboards(controller.signal).then(setBoards, (e: unknown) => {
      if ((e as Error).name !== 'AbortError') setError(e instanceof ApiError ? e.summary : (e as Error).message);
    });
    return () => controller.abort();
  }, []);

  return (
    <section className="page leaderboards-page" aria-labelledby="boards-title">
      <h1 id="boards-title">Leaderboards</h1>
      <p className="lead">
        Set a display name on <Link to="/me">your page</Link> to appear by name.
      </p>
      {error ? (
        <p className="error" role="alert">
          {error}
        </p>
      ) : null}
      {!boards && !error ? <p role="status">Loading…</p> : null}
      {boards ? (
        <div className="boards">
          <table aria-label="Top contributors">
            <caption>Top contributors: the best-rated published solutions (95% Wilson lower bound)</caption>
            <thead>
              <tr>
                <th scope="col">#</th>
                <th scope="col">Name</th>
                <th scope="col">Best score</th>
                <th scope="col">Rated good</th>
                <th scope="col">Published</th>
              </tr>
            </thead>
            <tbody>
              {boards.contributors.length === 0 ? (
                <tr>
                  <td colSpan={5}>Nobody yet: publish from the studio.</td>
                </tr>
              ) : (
                boards.contributors.map((row) => (
                  <tr key={row.rank} className={row.you ? 'you' : undefined}>
                    <RankCells row={row} />
                    <td>{row.bestScore.toFixed(2)}</td>
                    <td>
                      {row.good} of {row.rated}
                    </td>
                    <td>{row.solutions}</td>
                  </tr>
                ))
              )}
            </tbody>
          </table>
          <table aria-label="Top raters">
            <caption>Top raters: votes that side with the reliability-weighted verdict</caption>
            <thead>
              <tr>
                <th scope="col">#</th>
                <th scope="col">Name</th>
                <th scope="col">Useful votes</th>
                <th scope="col">Votes</th>
              </tr>
            </thead>
            <tbody>
              {boards.raters.length === 0 ? (
                <tr>
                  <td colSpan={4}>
                    Nobody yet: <Link to="/rate">rate some animations</Link>.
                  </td>
                </tr>
              ) : (
                boards.raters.map((row) => (
                  <tr key={row.rank} className={row.you ? 'you' : undefined}>
                    <RankCells row={row} />
                    <td>{row.usefulVotes}</td>
                    <td>{row.votes}</td>
                  </tr>
                ))
              )}
            </tbody>
          </table>
        </div>
      ) : null}
    </section>
  );
}
