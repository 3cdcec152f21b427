/**
 * A view's camera as state (position and orbit target) and back: the same for the R³ view,
 * the S³ projection view and the orientation view, each a perspective camera orbiting with
 * three's OrbitControls (y up).
 */
import type { Camera } from 'three';
import type { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import type { CameraState } from '../state/schema';

/** The camera's position and the orbit's target. */
export function orbitCameraState(camera: Camera, orbit: OrbitControls): CameraState {
  const p = camera.position;
  const t = orbit.target;
  return { position: [p.x, p.y, p.z], target: [t.x, t.y, t.z] };
}

/** Puts the camera at `c` (y up) and updates the orbit; the caller renders. */
export function setOrbitCamera(camera: Camera, orbit: OrbitControls, c: CameraState): void {
  camera.position.set(...c.position);
  orbit.target.set(...c.target);
  camera.up.set(0, 1, 0);
  orbit.update();
}
