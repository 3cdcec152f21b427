/**
 * The S³ view: curves on S³ projected to R³ (thick `Line2`s fed straight from the sampler's
 * wasm f32 buffers), the control polygon and nets as projected great arcs, the reference
 * grid, the point q(t) of the orientation player, and draggable control points (mouse and
 * touch through `DragControls`) under an orbit camera. Renders on demand.
 *
 * Dragging keeps a point on S³: the figure unprojects the dragged 3D position with the current
 * projection and inverse 4D rotation. In the w = 0 view a point is dragged on the sphere of
 * radius √(1 − h²) its hidden component h allows (for the thesis's data, h = 0: the unit
 * sphere), found by casting the pointer ray at it.
 */
import {
  AmbientLight,
  AxesHelper,
  Color,
  DirectionalLight,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
  type Object3D,
} from 'three';
import { DragControls } from 'three/addons/controls/DragControls.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { spreadLabels } from './labelLayout';
import type { ProjectionId } from '../core/s3api';
import type { CameraState } from '../state/schema';
import { orbitCameraState, setOrbitCamera } from './orbitCamera';
import { NET_COLOR, POLYGON_COLOR, SET_COLORS, seriesColor } from '../ui/palette';
import { WasmLine } from './wasmLine';
import { FrameTask } from '../ui/frameTask';
import { planeNormal } from './facing';
import { releaseRenderer, type GpuMemory } from './dispose';
import { t } from '../i18n';

export type Vec3 = [number, number, number];

export interface S3ViewEvents {
  /** A point is being dragged to p (in view coordinates). */
  onPointMove(index: number, p: Vec3): void;
  /** A drag ended. */
  onPointCommit(index: number): void;
  /** A point was picked (pointer down on it). */
  onPointSelect(index: number): void;
  /** The camera stopped moving. */
  onCameraCommit(camera: CameraState): void;
}

export const GRID_COLOR = '#b6bfcc';
const HANDLE_RADIUS = 0.045;
/** Emissive colour of a flagged point (where a curve is undefined). */
const FLAG_COLOR = 0xb91c1c;

/** Coordinates beyond which a point does not count for the camera's framing (near the pole). */
const FRAME_LIMIT = 6;

/** What the three axes of R³ show, per projection. */
const AXIS_NAMES: Record<ProjectionId, [string, string, string]> = {
  'stereo-neg': ['x', 'y', 'z'],
  'stereo-pos': ['x', 'y', 'z'],
  'stereo-pole': ['x', 'y', 'z'],
  w0: ['w', 'x', 'y'],
};

export class S3View {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(45, 1, 0.01, 500);
  readonly curves = SET_COLORS.map((c) => new WasmLine(c, 3));
  readonly polygon = new WasmLine(POLYGON_COLOR, 1.5, { opacity: 0.85 });
  readonly net = new WasmLine(NET_COLOR, 1.2, { opacity: 0.9 });
  readonly grid = new WasmLine(GRID_COLOR, 1, { opacity: 0.9 });
  readonly marker: Mesh;
  /** For each handle: radius of the sphere it is dragged on (w0), or ≤ 0 for free dragging. */
  dragRadius: (index: number) => number = () => -1;
  private readonly handles: Mesh[] = [];
  private readonly dragTargets: Mesh[] = [];
  private readonly handleGeometry = new SphereGeometry(1, 20, 14);
  private readonly axisLabels: CSS2DObject[] = [];
  private readonly orbit: OrbitControls;
  private readonly drag: DragControls;
  private readonly labels = new CSS2DRenderer();
  private readonly resizeObserver: ResizeObserver;
  private readonly ray = new Vector3();
  private readonly hit = new Vector3();
  /** The render, once per animation frame however often it is requested. */
  private readonly renderTask = new FrameTask(() => this.renderNow());
  private selected = -1;
  private flagged: readonly number[] = [];

  constructor(
    private readonly container: HTMLElement,
    readonly events: S3ViewEvents,
  ) {
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(new Color('#ffffff'));
    this.renderer.domElement.setAttribute('aria-label', t('s3.figure.canvas'));
    this.renderer.domElement.tabIndex = 0;
    container.appendChild(this.renderer.domElement);
    this.labels.domElement.className = 'labels';
    container.appendChild(this.labels.domElement);

    const axes = new AxesHelper(1.15);
    axes.renderOrder = -1;
    for (const m of [axes.material].flat()) {
      m.depthWrite = false;
      m.transparent = true;
      m.opacity = 0.6;
    }
    this.scene.add(axes);
    for (let k = 0; k < 3; k++) {
      const el = document.createElement('div');
      el.className = 's3-axis-label';
      const o = new CSS2DObject(el);
      o.position.set(k === 0 ? 1.25 : 0, k === 1 ? 1.25 : 0, k === 2 ? 1.25 : 0);
      this.axisLabels.push(o);
      this.scene.add(o);
    }
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 8);
    this.scene.add(sun);
    this.grid.object.renderOrder = -1;
    this.grid.material.depthWrite = false;
    this.scene.add(this.grid.object, this.polygon.object, this.net.object);
    for (let i = this.curves.length - 1; i >= 0; i--) {
      const c = this.curves[i]!;
      c.object.visible = false;
      c.object.renderOrder = this.curves.length - i;
      this.scene.add(c.object);
    }
    this.marker = new Mesh(this.handleGeometry, new MeshStandardMaterial({ color: 0x111827, emissive: 0x111827 }));
    this.marker.scale.setScalar(HANDLE_RADIUS * 0.8);
    this.marker.name = 'marker';
    this.marker.visible = false;
    this.scene.add(this.marker);

    // DragControls first: its pointerdown runs before OrbitControls' and disables orbiting.
    this.drag = new DragControls(this.dragTargets, this.camera, this.renderer.domElement);
    this.drag.addEventListener('dragstart', (e) => {
      this.orbit.enabled = false;
      const i = this.handles.indexOf(e.object as Mesh);
      if (i >= 0) this.events.onPointSelect(i);
    });
    this.drag.addEventListener('drag', (e) => {
      const i = this.handles.indexOf(e.object as Mesh);
      if (i < 0) return;
      const p = e.object.position;
      const r = this.dragRadius(i);
      if (r > 0) this.onSphere(p, r);
      this.events.onPointMove(i, [p.x, p.y, p.z]);
    });
    this.drag.addEventListener('dragend', (e) => {
      this.orbit.enabled = true;
      const i = this.handles.indexOf(e.object as Mesh);
      if (i >= 0) this.events.onPointCommit(i);
    });
    this.drag.addEventListener('hoveron', () => (this.renderer.domElement.style.cursor = 'grab'));
    this.drag.addEventListener('hoveroff', () => (this.renderer.domElement.style.cursor = ''));

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.enableDamping = false;
    this.orbit.addEventListener('change', () => this.requestRender());
    this.orbit.addEventListener('end', () => this.events.onCameraCommit(this.cameraState()));

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  /**
   * Moves p (on the pointer ray from the camera) onto the sphere of radius r about the origin:
   * the near intersection of the ray, or — when the ray misses — the sphere point closest to it.
   */
  private onSphere(p: Vector3, r: number): void {
    const o = this.camera.position;
    const d = this.ray.copy(p).sub(o).normalize();
    const b = o.dot(d);
    const disc = b * b - (o.lengthSq() - r * r);
    if (disc >= 0) {
      const near = -b - Math.sqrt(disc);
      const s = near >= 0 ? near : -b + Math.sqrt(disc);
      p.copy(o).addScaledVector(d, s);
    } else {
      this.hit.copy(o).addScaledVector(d, -b);
      p.copy(this.hit).setLength(r);
    }
  }

  private resize(): void {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    const dpr = this.renderer.getPixelRatio();
    for (const l of [...this.curves, this.polygon, this.net, this.grid]) l.setResolution(w * dpr, h * dpr);
    this.renderNow();
  }

  /** Names the axes after what they show (primed when a 4D rotation is applied). */
  setProjection(id: ProjectionId, rotated: boolean): void {
    AXIS_NAMES[id].forEach((n, k) => {
      const el = this.axisLabels[k]!.element;
      const text = rotated ? `${n}′` : n;
      if (el.textContent !== text) el.textContent = text;
    });
    this.requestRender();
  }

  /**
   * Shows the points (4 f32 each: x, y, z, visible) as handles named `names[i]`; handles are
   * rebuilt only when their number changes. Invisible points (at the pole, or beyond the clip
   * radius) are hidden and cannot be dragged.
   */
  setControlPoints(control: Float32Array, names: readonly string[]): void {
    const count = control.length / 4;
    if (this.handles.length !== count) {
      for (const h of this.handles.splice(0)) {
        this.scene.remove(h);
        (h.material as MeshStandardMaterial).dispose();
        for (const c of [...h.children]) c.removeFromParent();
      }
      for (let i = 0; i < count; i++) {
        const m = new Mesh(this.handleGeometry, new MeshStandardMaterial({ color: seriesColor(i) }));
        m.scale.setScalar(HANDLE_RADIUS);
        const tag = document.createElement('div');
        tag.className = 'point-label';
        const label = new CSS2DObject(tag);
        label.position.set(1.6, 1.6, 0);
        m.add(label);
        this.handles.push(m);
        this.scene.add(m);
      }
    }
    this.dragTargets.length = 0;
    for (let i = 0; i < count; i++) {
      const h = this.handles[i]!;
      const name = names[i] ?? `P${i}`;
      if (h.name !== name) {
        h.name = name;
        (h.children[0] as CSS2DObject).element.textContent = name;
      }
      const visible = control[4 * i + 3]! > 0;
      h.visible = visible;
      h.position.set(control[4 * i]!, control[4 * i + 1]!, control[4 * i + 2]!);
      if (visible) this.dragTargets.push(h);
    }
    this.select(this.selected);
  }

  /** Highlights point i (−1: none). */
  select(i: number): void {
    this.selected = i;
    this.handles.forEach((h, k) => {
      const flagged = this.flagged.includes(k);
      h.scale.setScalar(k === i ? HANDLE_RADIUS * 1.6 : HANDLE_RADIUS);
      (h.material as MeshStandardMaterial).emissive.set(flagged ? FLAG_COLOR : k === i ? 0x444444 : 0x000000);
      (h.children[0] as CSS2DObject).element.classList.toggle('flagged', flagged);
    });
    this.requestRender();
  }

  /** Marks the points where a curve is undefined (e.g. antipodal neighbours): red, with a red label. */
  flagPoints(indices: readonly number[]): void {
    if (indices.length === 0 && this.flagged.length === 0) return;
    this.flagged = indices;
    this.select(this.selected);
  }

  private show(line: WasmLine, data: Float32Array | null, source?: () => Float32Array): void {
    line.object.visible = data !== null && data.length > 0;
    if (data && data.length) line.update(data, source);
    this.requestRender();
  }

  /** Curve of parameter set `set` (null hides it); the active set is drawn thicker. */
  setCurve(set: number, line: Float32Array | null, active = false, source?: () => Float32Array): void {
    const c = this.curves[set];
    if (!c) return;
    c.setWidth(active ? 4 : 2.5);
    this.show(c, line, source);
  }

  setPolygon(line: Float32Array | null, source?: () => Float32Array): void {
    this.show(this.polygon, line, source);
  }

  setNet(line: Float32Array | null, source?: () => Float32Array): void {
    this.show(this.net, line, source);
  }

  setGrid(line: Float32Array | null, source?: () => Float32Array): void {
    this.show(this.grid, line, source);
  }

  /** The point q(t) of the player (hidden when not visible in this projection). */
  setMarker(x: number, y: number, z: number, visible: boolean): void {
    this.marker.visible = visible;
    this.marker.position.set(x, y, z);
    this.requestRender();
  }

  cameraState(): CameraState {
    return orbitCameraState(this.camera, this.orbit);
  }

  setCamera(c: CameraState): void {
    setOrbitCamera(this.camera, this.orbit, c);
    this.requestRender();
  }

  /**
   * Fits the camera to the unit sphere (the image of w = 0 under the stereographic projection,
   * or the w = 0 ball), the visible control points and the drawn curves: their bounding
   * sphere — centred on their box, with the unit sphere counted as a ball, not as its box —
   * fills the narrower field of view. Points beyond {@link FRAME_LIMIT} (near the projection's
   * pole) are left out, or one of them would shrink the rest to a corner. With `aim`, it
   * looks face-on at the plane the points nearly lie in (scene/facing.ts), from their side and
   * slightly from above, so that the curves' shape shows and a curve on the far side of the
   * sphere is seen in front; otherwise it keeps the viewing direction.
   */
  frame(control: Float32Array, aim = false): void {
    const lo = new Vector3(-1, -1, -1);
    const hi = new Vector3(1, 1, 1);
    const p = new Vector3();
    const mean = new Vector3();
    let n = 0;
    const pts: number[] = [];
    const take = (x: number, y: number, z: number): void => {
      if (!(Math.abs(x) <= FRAME_LIMIT && Math.abs(y) <= FRAME_LIMIT && Math.abs(z) <= FRAME_LIMIT)) return;
      p.set(x, y, z);
      lo.min(p);
      hi.max(p);
      pts.push(x, y, z);
    };
    for (let i = 0; i + 3 < control.length; i += 4) {
      if (control[i + 3]! <= 0) continue;
      take(control[i]!, control[i + 1]!, control[i + 2]!);
      mean.add(p.set(control[i]!, control[i + 1]!, control[i + 2]!));
      n++;
    }
    for (const c of this.curves) {
      const a = c.object.visible ? (c.geometry.getAttribute('instanceStart') as { data?: { array: ArrayLike<number> } } | undefined) : undefined;
      const arr = a?.data?.array;
      if (!arr) continue;
      // Segment layout (start xyz, end xyz): every start, at most ~512 of them per curve.
      const segs = Math.floor(arr.length / 6);
      const step = Math.max(1, Math.floor(segs / 512));
      for (let k = 0; k < segs; k += step) take(arr[6 * k]!, arr[6 * k + 1]!, arr[6 * k + 2]!);
    }
    const centre = lo.clone().add(hi).multiplyScalar(0.5);
    let radius = centre.length() + 1;
    for (let i = 0; i < pts.length; i += 3) radius = Math.max(radius, p.set(pts[i]!, pts[i + 1]!, pts[i + 2]!).distanceTo(centre));
    radius *= 1.08;
    let dir = this.camera.position.clone().sub(this.orbit.target).normalize();
    if (aim && n > 0) {
      // Face-on to the plane the points nearly lie in (seen from their side, a little from
      // above); without one, from the side of their centroid.
      const towards = mean.length() / n > 0.2 ? mean.clone().normalize() : dir;
      const normal = planeNormal(pts, [towards.x, towards.y, towards.z]);
      if (normal) dir = new Vector3(...normal).add(new Vector3(0, 0.3, 0)).normalize();
      else if (mean.length() / n > 0.2) dir = mean.normalize().add(new Vector3(0.25, 0.45, 0.25)).normalize();
    }
    const half = (this.camera.fov * Math.PI) / 360;
    const halfH = Math.atan(Math.tan(half) * this.camera.aspect);
    const dist = radius / Math.sin(Math.min(half, halfH));
    this.orbit.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(dir, dist);
    this.orbit.update();
    this.requestRender();
  }

  requestRender(): void {
    this.renderTask.schedule();
  }

  renderNow(): void {
    for (const l of [...this.curves, this.polygon, this.net, this.grid]) l.revive();
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
    spreadLabels(this.handles, this.camera, this.renderer.domElement.clientWidth, this.renderer.domElement.clientHeight);
  }

  /** Screen position (CSS px in the canvas) of handle i, for tests and tooltips. */
  screenPosition(i: number): { x: number; y: number } | undefined {
    const h = this.handles[i];
    if (!h) return undefined;
    const v = h.position.clone().project(this.camera);
    const el = this.renderer.domElement;
    return { x: ((v.x + 1) / 2) * el.clientWidth, y: ((1 - v.y) / 2) * el.clientHeight };
  }

  /** The drawable objects (for tests that inspect GPU buffers). */
  objects(): Object3D[] {
    return [...this.curves.map((c) => c.object), this.polygon.object, this.net.object, this.grid.object, this.marker, ...this.handles];
  }

  /** Releases the view (as `R3View.dispose`): frame, observer, controls, GPU resources, context. */
  dispose(): GpuMemory {
    this.renderTask.cancel();
    this.resizeObserver.disconnect();
    this.drag.dispose();
    this.orbit.dispose();
    this.handleGeometry.dispose();
    const left = releaseRenderer(this.renderer, this.scene);
    this.labels.domElement.remove();
    this.scene.clear();
    return left;
  }
}
