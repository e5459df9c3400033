/**
 * Counted nouns and dates in English, the client's one language. Intl's
 * plural rules rather than `n === 1`, so 0, 1.5 and negative counts come out
 * as English has them ("0 votes", "1 vote", "1.5 seconds").
 */
const rules = new Intl.PluralRules('en');
const numbers = new Intl.NumberFormat('en');

/** "1 vote", "2 votes", "1,204 votes"; `many` for irregular nouns ("1 day", "2 days" is regular; "person" → "people"). */
export function plural(count: number, one: string, many = `${one}s`): string {
  return `${numbers.format(count)} ${rules.select(count) === 'one' ? one : many}`;
}

/** The noun alone, for sentences whose number is said elsewhere ("needs" / "need"). */
export const pluralWord = (count: number, one: string, many = `${one}s`): string => (rules.select(count) === 'one' ? one : many);

const dateTime = new Intl.DateTimeFormat('en-GB', { dateStyle: 'medium', timeStyle: 'short', timeZone: 'UTC' });

/**
 * "17 Dec 2026, 09:30 UTC": a stored ISO time, the same on every machine
 * (the server's times are UTC; a browser's locale default gave "12/17/2026"
 * in one place and "17.12.2026" in another). "unknown date" for a bad string.
 */
export function formatDateTime(iso: string): string {
  const time = Date.parse(iso);
  return Number.isNaN(time) ? 'unknown date' : `${dateTime.format(time)} UTC`;
}
