import { useState } from 'react';
import { downloadBlob } from '../download';
import { BEST_FILE_KINDS, BEST_FILE_LABELS, bestFile, type BestFileKind, type BestSource } from './run-files';

/** "Files of the best": the run result, config, genome, clip and animation files, downloaded without publishing. */
export function BestFiles({ source, label = 'Files of the best' }: { source: BestSource | null; label?: string }) {
  const [problem, setProblem] = useState<string | null>(null);
  const [making, setMaking] = useState<BestFileKind | null>(null);
  const download = async (kind: BestFileKind) => {
    if (!source) return;
    setProblem(null);
    setMaking(kind);
    try {
      const file = await bestFile(kind, source);
      downloadBlob(file.filename, file.blob);
    } catch (e) {
      setProblem(`Could not make the ${kind} file: ${e instanceof Error ? e.message : String(e)}`);
    } finally {
      setMaking(null);
    }
  };
  return (
    <div className="best-files" role="group" aria-label={label}>
      {BEST_FILE_KINDS.map((kind) => (
        <button key={kind} type="button" disabled={!source || making !== null} onClick={() => void download(kind)}>
          {BEST_FILE_LABELS[kind]}
        </button>
      ))}
      {problem ? (
        <p className="error" role="alert">
          {problem}
        </p>
      ) : null}
    </div>
  );
}
