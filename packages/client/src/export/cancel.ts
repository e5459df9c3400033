/** An export the user cancelled (the page ignores it: nothing to report). */
export class ExportCancelled extends Error {
  override readonly name = 'ExportCancelled';
  constructor() {
    super('Export cancelled.');
  }
}
