/**
 * Where to press on the orientation view's rotate gizmo (three's TransformControls) to turn a
 * keyframe like a user: a point of the ring about one axis that the gizmo's own hover test
 * picks, also 3 px around it, so that a real pointer lands on the ring (the S³ scripting
 * handle's `gizmoPoint`, figure/scripting.ts).
 */
import type { S3Figure } from './s3figure';
import type { ScreenPoint } from './scripting';

/** The gizmo internals `gizmoPoint` reads (three's TransformControls: its picker meshes and hover test). */
interface Gizmo {
  axis: string | null;
  visible?: boolean;
  pointerHover(p: { x: number; y: number; button: number }): void;
  _gizmo: { picker: { rotate: { children: { name: string; geometry: { attributes: { position: { count: number; getX(i: number): number; getY(i: number): number; getZ(i: number): number } } }; matrixWorld: unknown }[] } } };
}

/** The point (CSS px in the orientation view's canvas), or undefined when no point of the ring is picked. */
export function gizmoPoint(fig: S3Figure, axis: 'X' | 'Y' | 'Z'): ScreenPoint | undefined {
  const body = fig.body;
  const g = body.gizmo as unknown as Gizmo;
  body.renderNow();
  const camera = body.camera;
  const el = body.renderer.domElement;
  const ring = g._gizmo.picker.rotate.children.find((c) => c.name === axis);
  if (!ring) return undefined;
  const pos = ring.geometry.attributes.position;
  const v = camera.position.clone();
  const centre = body.body.position.clone().project(camera);
  const picks = (x: number, y: number): boolean => {
    g.pointerHover({ x, y, button: -1 });
    return g.axis === axis;
  };
  const px = 2 / el.clientWidth;
  const py = 2 / el.clientHeight;
  try {
    for (let i = 0; i < pos.count; i++) {
      v.set(pos.getX(i), pos.getY(i), pos.getZ(i)).applyMatrix4(ring.matrixWorld as never).project(camera);
      // A little inside the tube's silhouette, towards the gizmo's centre.
      const x = centre.x + 0.96 * (v.x - centre.x);
      const y = centre.y + 0.96 * (v.y - centre.y);
      if (Math.abs(x) > 0.85 || Math.abs(y) > 0.85) continue;
      if ([[0, 0], [3, 0], [-3, 0], [0, 3], [0, -3]].every(([dx, dy]) => picks(x + dx! * px, y + dy! * py))) {
        return { x: ((x + 1) / 2) * el.clientWidth, y: ((1 - y) / 2) * el.clientHeight };
      }
    }
    return undefined;
  } finally {
    // Leave the gizmo un-hovered, as the pointer left it.
    g.pointerHover({ x: 2, y: 2, button: -1 });
  }
}
