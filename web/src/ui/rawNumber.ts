/**
 * Typed entries of a lil-gui number slider that reach the core unclamped. lil-gui clamps
 * what is typed into a slider's number field to the slider's range on every keystroke, so a
 * value beyond the hard range would be silently replaced by the range's end. For the shape
 * parameters the core must see what was typed: a value beyond the hard range, NaN or ±∞ is
 * then refused with the core's message (naming the parameter, the value and the allowed
 * range) and the previous state is kept.
 *
 * With this helper, typing no longer changes the value keystroke by keystroke; the entry is
 * committed on Enter or blur. A finite value within [min, max] is set on the controller as
 * lil-gui would set it (its onChange, then its onFinishChange); anything else — beyond the
 * range, ±∞, or text that is not a number (NaN) — is handed unchanged to `outside`. The
 * slider itself, the arrow keys, the wheel and vertical dragging in the field keep lil-gui's
 * own (clamped) behaviour.
 */
import type { Controller } from 'lil-gui';

/** Routes typed entries of `c`'s number field as described above; returns `c`. */
export function rawNumberEntry(c: Controller, min: number, max: number, outside: (value: number) => void): Controller {
  const input = c.domElement.querySelector('input');
  if (!input) return c;
  // Listeners in the capture phase on the controller's element run before lil-gui's own
  // listeners on the field: its clamping 'input' handler never sees a keystroke, and the
  // committed text is read before its 'blur' handler puts the model's value back.
  c.domElement.addEventListener(
    'input',
    (e) => {
      if (e.target === input) e.stopPropagation();
    },
    true,
  );
  c.domElement.addEventListener(
    'blur',
    (e) => {
      if (e.target !== input) return;
      const text = input.value.trim();
      if (text === '') return;
      const value = Number(text);
      if (value === c.getValue()) return;
      if (Number.isFinite(value) && value >= min && value <= max) c.setValue(value);
      else outside(value);
    },
    true,
  );
  return c;
}
