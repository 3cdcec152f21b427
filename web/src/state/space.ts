/**
 * Which space a link is in, without the S³ link parser: the app's entry and the embed page ask
 * this before they load either app (so that the R³ app's entry carries no S³ code).
 */

/** True when a hash is an S³ link (`space=s3`). */
export function isS3Hash(hash: string): boolean {
  const raw = hash.startsWith('#') ? hash.slice(1) : hash;
  try {
    return new URLSearchParams(raw).get('space') === 's3';
  } catch {
    return false;
  }
}
