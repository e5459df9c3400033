import { useId, type ReactNode } from 'react';
import { formatParamValue, type FieldErrors, type FieldKey, type ParamInput } from './form-model';

export interface FieldProps {
  label: string;
  field: FieldKey;
  errors: FieldErrors;
  hint?: ReactNode;
  className?: string;
  children(props: { id: string; 'aria-invalid'?: true; 'aria-describedby'?: string }): ReactNode;
}

/** A labelled control with its hint and, when invalid, its error (role="alert", linked by aria-describedby). */
export function Field({ label, field, errors, hint, className, children }: FieldProps) {
  const id = useId();
  const messages = errors[field];
  const errorId = `${id}-error`;
  const hintId = `${id}-hint`;
  const describedBy = [messages ? errorId : '', hint ? hintId : ''].filter(Boolean).join(' ');
  return (
    <div className={`field${messages ? ' invalid' : ''}${className ? ` ${className}` : ''}`}>
      <label htmlFor={id}>{label}</label>
      {children({ id, ...(messages ? { 'aria-invalid': true as const } : {}), ...(describedBy ? { 'aria-describedby': describedBy } : {}) })}
      {hint ? (
        <span className="hint" id={hintId}>
          {hint}
        </span>
      ) : null}
      {messages ? (
        <p className="field-error" id={errorId} role="alert">
          {messages.map((m, i) => (
            <span key={i}>{m}</span>
          ))}
        </p>
      ) : null}
    </div>
  );
}

export interface ParamControlProps {
  control: { id: string; 'aria-invalid'?: true; 'aria-describedby'?: string };
  param: ParamInput;
  value: string;
  onChange(typed: string): void;
}

/** An optimiser parameter's input, by its kind: a number input, or a select for a flag or a choice. */
export function ParamControl({ control, param, value, onChange }: ParamControlProps) {
  if (param.kind === 'boolean' || param.kind === 'enum') {
    const options = param.kind === 'boolean' ? [true, false] : (param.options ?? []);
    return (
      <select {...control} value={value} onChange={(e) => onChange(e.currentTarget.value)}>
        {/* Without a default the parameter may be left out; with one, blank would only repeat it. */}
        {param.default === undefined || value === '' ? <option value="">{param.default === undefined ? 'not set' : `default (${formatParamValue(param.default)})`}</option> : null}
        {options.map((option) => (
          <option key={String(option)} value={String(option)}>
            {formatParamValue(option)}
          </option>
        ))}
      </select>
    );
  }
  return (
    <input
      {...control}
      type="number"
      step={param.step}
      {...(param.min !== undefined ? { min: param.min } : {})}
      {...(param.max !== undefined ? { max: param.max } : {})}
      placeholder={param.placeholder}
      value={value}
      onChange={(e) => onChange(e.currentTarget.value)}
    />
  );
}

