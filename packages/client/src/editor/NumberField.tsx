import { useEffect, useId, useState } from 'react';

export interface NumberFieldProps {
  label: string;
  value: number;
  /** Shown after the label, e.g. "m" or "rad". */
  unit?: string;
  step?: number;
  /** Called with each parseable value typed; throwing refuses it (the field shows the message). */
  onValue: (value: number) => void;
  onDone?: () => void;
}

/** A number input that edits as the user types, keeps the text while it is not yet a number, and shows a refused value's reason. */
export function NumberField({ label, value, unit, step = 0.01, onValue, onDone }: NumberFieldProps) {
  const id = useId();
  const [text, setText] = useState(String(value));
  const [error, setError] = useState<string | null>(null);
  useEffect(() => {
    setText((old) => (Number(old) === value ? old : String(value)));
  }, [value]);
  return (
    <div className="field editor-number">
      <label htmlFor={id}>
        {label}
        {unit ? ` (${unit})` : ''}
      </label>
      <input
        id={id}
        type="number"
        step={step}
        value={text}
        aria-invalid={error ? true : undefined}
        aria-describedby={error ? `${id}-error` : undefined}
        onChange={(e) => {
          const next = e.currentTarget.value;
          setText(next);
          const n = Number(next);
          if (next.trim() === '' || !Number.isFinite(n)) {
            setError('a number');
            return;
          }
          try {
            onValue(n);
            setError(null);
          } catch (err) {
            setError(err instanceof Error ? err.message : String(err));
          }
        }}
        onBlur={() => {
          setText(String(value));
          setError(null);
          onDone?.();
        }}
      />
      {error ? (
        <span className="field-error" id={`${id}-error`}>
          {error}
        </span>
      ) : null}
    </div>
  );
}
