import { fileURLToPath } from 'node:url';

/** The server package's folder (packages/server). */
export const SERVER_DIR = fileURLToPath(new URL('../../', import.meta.url));
/** The repository root. */
export const REPO_ROOT = fileURLToPath(new URL('../../../../', import.meta.url));
/** The default database: data/crowdanim.db at the repository root. */
export const DEFAULT_DB_FILE = fileURLToPath(new URL('../../../../data/crowdanim.db', import.meta.url));
/** Where the client's production build lands. */
export const DEFAULT_CLIENT_DIR = fileURLToPath(new URL('../../../client/dist/', import.meta.url));
/** The committed demo set. */
export const DEMO_SET_FILE = fileURLToPath(new URL('../../demo/solutions.json', import.meta.url));
