/**
 * glTF binary (.glb) of the S³ orientation view: the rigid body with its axes, animated by a
 * quaternion track sampled from the quaternion spline (glTF stores xyzw; our arrays are
 * scalar-first wxyz). three's GLTFLoader and Blender read it back.
 */
import { AnimationClip, QuaternionKeyframeTrack, Scene, type Object3D } from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';

export interface OrientationAnimation {
  seconds: number;
  /** Sample times (s). */
  times: number[];
  /** Sampled quaternions, wxyz per time, without sign flips between samples. */
  quaternions: number[];
}

export const BODY_NODE = 'ShapeSplinesBody';

/** The .glb bytes of `body` (cloned, rest orientation) turning by `anim`. */
export async function orientationGlb(body: Object3D, anim: OrientationAnimation): Promise<ArrayBuffer> {
  const node = body.clone(true);
  node.name = BODY_NODE;
  node.quaternion.identity();
  const scene = new Scene();
  scene.name = 'Shape Splines orientation';
  scene.add(node);
  const xyzw = new Float32Array(anim.quaternions.length);
  for (let i = 0; i + 3 < anim.quaternions.length; i += 4) {
    xyzw[i] = anim.quaternions[i + 1]!;
    xyzw[i + 1] = anim.quaternions[i + 2]!;
    xyzw[i + 2] = anim.quaternions[i + 3]!;
    xyzw[i + 3] = anim.quaternions[i]!;
  }
  const track = new QuaternionKeyframeTrack(`${BODY_NODE}.quaternion`, anim.times, Array.from(xyzw));
  const clip = new AnimationClip('orientation', anim.seconds, [track]);
  const out = await new GLTFExporter().parseAsync(scene, { binary: true, animations: [clip] });
  if (!(out instanceof ArrayBuffer)) throw new Error('the glTF exporter did not produce binary output');
  return out;
}

/** CSV of the sampled quaternions with time and angular velocity: t, w, x, y, z, |ω|. */
export function quaternionCsv(anim: OrientationAnimation, omega: ArrayLike<number>): string {
  const rows = ['time_s,w,x,y,z,omega'];
  for (let k = 0; k < anim.times.length; k++) {
    const q = anim.quaternions.slice(4 * k, 4 * k + 4);
    rows.push([anim.times[k], ...q, omega[k] ?? ''].join(','));
  }
  return `${rows.join('\n')}\n`;
}
