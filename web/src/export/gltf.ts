/**
 * glTF binary (.glb) of the S³ scene: the rigid body of the orientation view with its axes,
 * animated by a quaternion track sampled from the curve on S³ (glTF stores xyzw; our arrays
 * are scalar-first wxyz), and the projection view's curves (one per parameter set) and control
 * polygon as plain line geometry in the view's R³ coordinates (the app's fat `Line2` lines do
 * not export, so each is copied into a `LineSegments`). three's GLTFLoader and Blender read it.
 */
import { AnimationClip, BufferGeometry, Float32BufferAttribute, Group, LineBasicMaterial, LineSegments, QuaternionKeyframeTrack, Scene, type Object3D } from 'three';
import { GLTFExporter } from 'three/addons/exporters/GLTFExporter.js';
import { t } from '../i18n';

export interface OrientationAnimation {
  seconds: number;
  /** Sample times (s). */
  times: number[];
  /** Sampled quaternions, wxyz per time, without sign flips between samples. */
  quaternions: number[];
}

/** A polyline of the projection view in segment layout: x, y, z of both ends per segment (f32). */
export interface SceneLine {
  /** Node name (letters and digits: loaders rewrite other characters). */
  name: string;
  color: string;
  segments: ArrayLike<number>;
}

export const BODY_NODE = 'ShapeSplinesBody';
/** The group holding the projection view's lines. */
export const PROJECTION_NODE = 'ShapeSplinesProjection';
/** Curve nodes are named this and the set's letter (ShapeSplinesCurveA …). */
export const CURVE_NODE = 'ShapeSplinesCurve';

/** A `LineSegments` copy of a segment-layout polyline (the data is copied: it may be a wasm view). */
export function lineNode(line: SceneLine): LineSegments {
  const g = new BufferGeometry();
  g.setAttribute('position', new Float32BufferAttribute(Float32Array.from(line.segments), 3));
  const node = new LineSegments(g, new LineBasicMaterial({ color: line.color }));
  node.name = line.name;
  return node;
}

/** The .glb bytes of `body` (cloned, rest orientation) turning by `anim`, beside the projected `lines`. */
export async function orientationGlb(body: Object3D, anim: OrientationAnimation, lines: readonly SceneLine[] = []): Promise<ArrayBuffer> {
  const node = body.clone(true);
  node.name = BODY_NODE;
  node.quaternion.identity();
  const scene = new Scene();
  scene.name = 'Shape Splines orientation';
  scene.add(node);
  const projection = new Group();
  projection.name = PROJECTION_NODE;
  for (const l of lines) if (l.segments.length >= 6) projection.add(lineNode(l));
  if (projection.children.length) scene.add(projection);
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
  if (!(out instanceof ArrayBuffer)) throw new Error(t('export.gltfNotBinary'));
  return out;
}
