/**
 * Share links: short states stay readable (`#v=2&family=…`); long ones (say 30 keyframes or
 * a 100-point polygon) are deflated into a versioned payload `#z=1.<base64url>` whose
 * content is the same readable hash. Reading inflates it and parses it field by field like
 * any other link; a corrupt payload gives a notice and the default state.
 *
 * Limits (a link is clicked on trust, so none of them can hang the tab): a readable hash of
 * more than `MAX_INFLATED` characters and a compressed payload of more than `MAX_PACKED`
 * characters are refused by their length, before anything decodes them; a payload is inflated
 * in small chunks and inflation stops as soon as the output passes `MAX_INFLATED` (a
 * decompression bomb costs at most about two megabytes, not the gigabyte it would inflate to).
 * A page unpacks its link once: the last result is kept.
 */
import { Inflate, deflateSync, strFromU8, strToU8 } from 'fflate';
import { warn, type LinkNotice } from './notice';

/** Hashes longer than this many characters are compressed. */
export const COMPRESS_OVER = 1200;
const PAYLOAD_VERSION = '1';
/** Largest readable (inflated) hash accepted, in bytes or characters. */
export const MAX_INFLATED = 1 << 20;
/** Largest compressed payload accepted, in base64url characters (a valid state of
 * `MAX_INFLATED` characters deflates to well under half its size). */
export const MAX_PACKED = 768 * 1024;
/** Input chunk of the streaming inflation: deflate expands at most ~1032×, so one chunk
 * produces at most about 1 MB before the limit is checked again. */
const INFLATE_CHUNK = 1024;

function toBase64Url(bytes: Uint8Array): string {
  let s = '';
  for (const b of bytes) s += String.fromCharCode(b);
  return btoa(s).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

class TooLarge extends Error {}

/** Inflates `bytes`, giving up (TooLarge) as soon as the output passes `limit` bytes. */
function inflateBounded(bytes: Uint8Array, limit: number): Uint8Array {
  const chunks: Uint8Array[] = [];
  let size = 0;
  let done = false;
  const inflater = new Inflate((chunk, final) => {
    size += chunk.length;
    if (size > limit) throw new TooLarge();
    chunks.push(chunk);
    done ||= final;
  });
  for (let i = 0; i < bytes.length; i += INFLATE_CHUNK) {
    const end = Math.min(bytes.length, i + INFLATE_CHUNK);
    inflater.push(bytes.subarray(i, end), end === bytes.length);
  }
  if (bytes.length === 0 || !done) throw new Error('truncated');
  const out = new Uint8Array(size);
  let at = 0;
  for (const c of chunks) (out.set(c, at), (at += c.length));
  return out;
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

export interface Unpacked {
  /** The readable hash ('' when the link was refused). */
  hash: string;
  /** Why the link was refused, if it was. */
  notice?: LinkNotice;
}

let last: { input: string; result: Unpacked } | undefined;

/** The readable hash of a link's hash ('#…' or '…'); compressed payloads are inflated. The
 * result of the last call is kept, so a page that asks several times unpacks once. */
export function unpackHash(hash: string): Unpacked {
  if (last?.input === hash) return { ...last.result };
  const result = unpack(hash);
  last = { input: hash, result };
  return { ...result };
}

function unpack(hash: string): Unpacked {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  if (!raw.startsWith('z=')) {
    if (raw.length > MAX_INFLATED) return { hash: '', notice: warn('linkTooLong', { length: raw.length, max: MAX_INFLATED }) };
    return { hash: raw };
  }
  const payload = raw.slice(2);
  const dot = payload.indexOf('.');
  const version = dot < 0 ? '' : payload.slice(0, dot);
  if (version !== PAYLOAD_VERSION) {
    return { hash: '', notice: warn('z.unknownFormat', { text: JSON.stringify(version.slice(0, 8)) }) };
  }
  const data = payload.slice(dot + 1);
  if (data.length > MAX_PACKED) return { hash: '', notice: warn('z.tooLong', { length: data.length, max: MAX_PACKED }) };
  try {
    return { hash: strFromU8(inflateBounded(fromBase64Url(data), MAX_INFLATED)) };
  } catch (e) {
    if (e instanceof TooLarge) return { hash: '', notice: warn('z.tooLarge', { max: MAX_INFLATED }) };
    return { hash: '', notice: warn('z.damaged') };
  }
}

