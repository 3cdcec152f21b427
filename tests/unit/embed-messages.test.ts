/** The embed protocol's command parser: only well-formed version-1 commands pass. */
import { describe, expect, it } from 'vitest';
import { parseCommand, PROTOCOL, PROTOCOL_VERSION } from '../../web/src/pages/embedMessages';

const base = { protocol: PROTOCOL, version: PROTOCOL_VERSION };

describe('embed protocol commands', () => {
  it('accepts getState and setState, with an optional string or number id', () => {
    expect(parseCommand({ ...base, command: 'getState' })).toEqual({ command: 'getState', id: undefined });
    expect(parseCommand({ ...base, command: 'getState', id: 3 })).toEqual({ command: 'getState', id: 3 });
    expect(parseCommand({ ...base, command: 'setState', state: 'v=2', id: 'x' })).toEqual({ command: 'setState', state: 'v=2', id: 'x' });
  });

  it('rejects everything else', () => {
    const bad: unknown[] = [
      null, undefined, 'getState', 42, [], [{ ...base, command: 'getState' }],
      { command: 'getState' }, { ...base, protocol: 'other', command: 'getState' }, { ...base, version: 2, command: 'getState' }, { ...base, version: '1', command: 'getState' },
      { ...base, command: 'eval', code: 'alert(1)' }, { ...base, command: 'setState' }, { ...base, command: 'setState', state: 5 },
      { ...base, command: 'setState', state: 'x'.repeat((1 << 20) + 1) }, { ...base, command: 'getState', id: { a: 1 } }, { ...base, command: 'getState', id: null },
    ];
    for (const b of bad) expect(parseCommand(b)).toBeUndefined();
  });
});
