/**
 * Share links: short states stay readable (`#v=2&family=…`); long ones (say 30 keyframes or
 * a 100-point polygon) are deflated into a versioned payload `#z=1.<base64url>` whose
 * content is the same readable hash. Reading inflates it and parses it field by field like
 * any other link; a corrupt payload gives a notice and the default state.
 */
import { deflateSync, inflateSync, strFromU8, strToU8 } from 'fflate';
import { warn, type LinkNotice } from './notice';

/** Hashes longer than this many characters are compressed. */
export const COMPRESS_OVER = 1200;
const PAYLOAD_VERSION = '1';
/** Largest inflated payload accepted (a guard against decompression bombs). */
const MAX_INFLATED = 1 << 20;

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (const b of bytes) s += String.fromCharCode(b);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  const s = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

/** The hash to put in a link (without '#'): `readable` itself, or its compressed form. */
export function packHash(readable: string): string {
  if (readable.length <= COMPRESS_OVER) return readable;
  return `z=${PAYLOAD_VERSION}.${toBase64Url(deflateSync(strToU8(readable), { level: 9 }))}`;
}

/** The readable hash of a link's hash ('#…' or '…'); compressed payloads are inflated. */
export function unpackHash(hash: string): { hash: string; notice?: LinkNotice } {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!raw.startsWith('z=')) return { hash: raw };
  const payload = raw.slice(2);
  const dot = payload.indexOf('.');
  const version = dot < 0 ? '' : payload.slice(0, dot);
  if (version !== PAYLOAD_VERSION) {
    return { hash: '', notice: warn('z.unknownFormat', { text: JSON.stringify(version.slice(0, 8)) }) };
  }
  try {
    const bytes = inflateSync(fromBase64Url(payload.slice(dot + 1)), { out: undefined });
    if (bytes.length > MAX_INFLATED) throw new Error('too large');
    return { hash: strFromU8(bytes) };
  } catch {
    return { hash: '', notice: warn('z.damaged') };
  }
}
