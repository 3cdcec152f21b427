/**
 * The R³ view: a three.js scene with the curve (thick `Line2` fed from wasm memory), its
 * control polygon, draggable control points (mouse and touch, through `DragControls`), an
 * orbit camera, a grid in the z = 0 plane and named axes with tick values (scene/r3axes.ts). Renders on demand, not in a loop.
 */
import {
  Color,
  Mesh,
  MeshStandardMaterial,
  AmbientLight,
  DirectionalLight,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  Vector3,
  WebGLRenderer,
  type Object3D,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { DragControls } from 'three/addons/controls/DragControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import { spreadLabels } from './labelLayout';
import type { Vec3 } from '../core/api';
import type { CameraState } from '../state/schema';
import { orbitCameraState, setOrbitCamera } from './orbitCamera';
import { COMB_COLOR, NET_COLOR, POLYGON_COLOR, SET_COLORS, seriesColor } from '../ui/palette';
import { WasmLine } from './wasmLine';
import { R3Axes } from './r3axes';
import { FrameTask } from '../ui/frameTask';
import { releaseRenderer, type GpuMemory } from './dispose';
import { t } from '../i18n';

export interface R3ViewEvents {
  /** A control point moved (during a drag). */
  onPointMove(index: number, p: Vec3): void;
  /** A drag ended (commit to history / URL). */
  onPointCommit(index: number): void;
  /** A control point was picked (pointer down on it). */
  onPointSelect(index: number): void;
  /** The camera stopped moving. */
  onCameraCommit(camera: CameraState): void;
  /** A joint badge was clicked or tapped (joint `index`, in the order of `setJoints`). */
  onJointSelect(index: number): void;
}

export class R3View {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(45, 1, 0.01, 1000);
  /** One curve per parameter set A–D (set A drawn last, on top). */
  readonly curves = SET_COLORS.map((c, i) => new WasmLine(c, i === 0 ? 4 : 3));
  readonly polygon = new WasmLine(POLYGON_COLOR, 1.5, { opacity: 0.8 });
  readonly net = new WasmLine(NET_COLOR, 1.2, { opacity: 0.9 });
  readonly comb = new WasmLine(COMB_COLOR, 1, { opacity: 0.85 });
  private readonly axes = new R3Axes();
  private readonly jointLabels: CSS2DObject[] = [];
  private selected = -1;
  private readonly orbit: OrbitControls;
  private readonly drag: DragControls;
  private readonly labels = new CSS2DRenderer();
  private readonly handles: Mesh[] = [];
  private readonly handleGeometry = new SphereGeometry(1, 24, 16);
  private readonly resizeObserver: ResizeObserver;
  /** The render, once per animation frame however often it is requested. */
  private readonly renderTask = new FrameTask(() => this.renderNow());
  private handleRadius = 0.12;

  constructor(
    private readonly container: HTMLElement,
    readonly events: R3ViewEvents,
  ) {
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(new Color('#ffffff'));
    this.renderer.domElement.setAttribute('aria-label', t('figure.canvas'));
    this.renderer.domElement.tabIndex = 0;
    container.appendChild(this.renderer.domElement);
    this.labels.domElement.className = 'labels';
    container.appendChild(this.labels.domElement);

    this.scene.add(this.axes.object);
    this.scene.add(new AmbientLight(0xffffff, 1.6));
    const sun = new DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 8);
    this.scene.add(sun);
    this.scene.add(this.polygon.object, this.net.object, this.comb.object);
    for (let i = this.curves.length - 1; i >= 0; i--) {
      const c = this.curves[i]!;
      c.object.visible = false;
      c.object.renderOrder = this.curves.length - i;
      this.scene.add(c.object);
    }
    this.net.object.visible = false;
    this.comb.object.visible = false;

    // DragControls first: its pointerdown runs before OrbitControls' and disables orbiting.
    this.drag = new DragControls(this.handles, this.camera, this.renderer.domElement);
    this.drag.addEventListener('dragstart', (e) => {
      this.orbit.enabled = false;
      const i = this.handles.indexOf(e.object as Mesh);
      if (i >= 0) this.events.onPointSelect(i);
    });
    this.drag.addEventListener('drag', (e) => {
      const i = this.handles.indexOf(e.object as Mesh);
      if (i >= 0) {
        const p = e.object.position;
        this.events.onPointMove(i, [p.x, p.y, p.z]);
      }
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

  private resize(): void {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    const dpr = this.renderer.getPixelRatio();
    for (const l of [...this.curves, this.polygon, this.net, this.comb]) l.setResolution(w * dpr, h * dpr);
    this.renderNow();
  }

  /** Shows `points` as draggable handles (rebuilt only when their number changes). */
  setControlPoints(points: readonly Vec3[]): void {
    if (this.handles.length !== points.length) {
      for (const h of this.handles.splice(0)) {
        this.scene.remove(h);
        (h.material as MeshStandardMaterial).dispose();
        for (const c of [...h.children]) c.removeFromParent();
      }
      points.forEach((_, i) => {
        const m = new Mesh(this.handleGeometry, new MeshStandardMaterial({ color: seriesColor(i) }));
        m.scale.setScalar(this.handleRadius);
        m.name = `P${i}`;
        const tag = document.createElement('div');
        tag.className = 'point-label';
        tag.textContent = `P${i}`;
        const label = new CSS2DObject(tag);
        label.position.set(1.6, 1.6, 0);
        m.add(label);
        this.handles.push(m);
        this.scene.add(m);
      });
    }
    points.forEach((p, i) => this.handles[i]!.position.set(p[0], p[1], p[2]));
    this.select(this.selected);
    this.requestRender();
  }

  /** Highlights control point `i` (−1: none). */
  select(i: number): void {
    this.selected = i;
    this.handles.forEach((h, k) => {
      h.scale.setScalar(k === i ? this.handleRadius * 1.5 : this.handleRadius);
      (h.material as MeshStandardMaterial).emissive.set(k === i ? 0x333333 : 0x000000);
    });
    this.requestRender();
  }

  /** Moves one handle without rebuilding (for programmatic edits). */
  setControlPoint(i: number, p: Vec3): void {
    this.handles[i]?.position.set(p[0], p[1], p[2]);
    this.requestRender();
  }

  /** Points curve `set` at a sampler's current wasm buffer (null hides it); `changed`: the floats rewritten (WasmLine.update). */
  setCurve(set: number, line: Float32Array | null, source?: () => Float32Array, changed?: readonly [number, number]): void {
    const c = this.curves[set];
    if (!c) return;
    c.object.visible = line !== null && line.length > 0;
    if (line && line.length) c.update(line, source, changed);
    this.requestRender();
  }

  setPolygon(polygon: Float32Array, source?: () => Float32Array): void {
    this.polygon.update(polygon, source);
    this.requestRender();
  }

  /** The segments' control nets (null hides them). */
  setNet(net: Float32Array | null, source?: () => Float32Array): void {
    this.net.object.visible = net !== null && net.length > 0;
    if (net && net.length) this.net.update(net, source);
    this.requestRender();
  }

  /** The curvature comb (null hides it). */
  setComb(comb: Float32Array | null, source?: () => Float32Array, changed?: readonly [number, number]): void {
    this.comb.object.visible = comb !== null && comb.length > 0;
    if (comb && comb.length) this.comb.update(comb, source, changed);
    this.requestRender();
  }

  /**
   * Joint markers: a badge per joint at its position with its class (e.g. "G2") and the
   * measured residuals as its tooltip (and on tap); a click also reports the joint
   * (`onJointSelect`). Rebuilt only when the joint count changes.
   */
  setJoints(joints: readonly { position: Vec3; badge: string; level: number; detail: string }[]): void {
    while (this.jointLabels.length > joints.length) this.jointLabels.pop()!.removeFromParent();
    while (this.jointLabels.length < joints.length) {
      const el = document.createElement('button');
      el.type = 'button';
      el.className = 'joint-badge';
      const o = new CSS2DObject(el);
      // A click shows or hides the residuals and selects the joint for editing.
      el.addEventListener('click', () => {
        el.classList.toggle('open');
        const i = this.jointLabels.indexOf(o);
        if (i >= 0) this.events.onJointSelect(i);
      });
      this.scene.add(o);
      this.jointLabels.push(o);
    }
    joints.forEach((j, i) => {
      const o = this.jointLabels[i]!;
      o.position.set(...j.position);
      const el = o.element as HTMLButtonElement;
      if (el.dataset.badge !== j.badge) {
        el.dataset.badge = j.badge;
        el.textContent = j.badge;
      }
      el.dataset.level = String(j.level);
      el.title = j.detail;
      el.setAttribute('aria-label', t('figure.jointLabel', { i, badge: j.badge, detail: j.detail }));
    });
    this.requestRender();
  }

  cameraState(): CameraState {
    return orbitCameraState(this.camera, this.orbit);
  }

  setCamera(c: CameraState): void {
    setOrbitCamera(this.camera, this.orbit, c);
    this.requestRender();
  }

  /** Fits the camera to the control points (keeping the viewing direction). */
  frame(points: readonly Vec3[]): void {
    if (points.length === 0) return;
    const lo = new Vector3(Infinity, Infinity, Infinity);
    const hi = new Vector3(-Infinity, -Infinity, -Infinity);
    for (const p of points) {
      lo.min(new Vector3(...p));
      hi.max(new Vector3(...p));
    }
    const centre = lo.clone().add(hi).multiplyScalar(0.5);
    const radius = Math.max(1, hi.distanceTo(lo) / 2);
    const dir = this.camera.position.clone().sub(this.orbit.target).normalize();
    // Fit the bounding sphere in the narrower of the vertical and horizontal fields of view.
    const half = (this.camera.fov * Math.PI) / 360;
    const halfH = Math.atan(Math.tan(half) * this.camera.aspect);
    const dist = (radius / Math.sin(Math.min(half, halfH))) * 1.05;
    this.orbit.target.copy(centre);
    this.camera.position.copy(centre).addScaledVector(dir, dist);
    this.orbit.update();
    this.requestRender();
  }

  requestRender(): void {
    this.renderTask.schedule();
  }

  private firstFrameMarked = false;

  renderNow(): void {
    for (const l of [...this.curves, this.polygon, this.net, this.comb]) l.revive();
    this.renderer.render(this.scene, this.camera);
    const size = this.renderer.domElement;
    this.axes.update(this.camera, size.clientWidth, size.clientHeight);
    this.labels.render(this.scene, this.camera);
    spreadLabels(this.handles, this.camera, size.clientWidth, size.clientHeight, this.jointLabels.map((o) => o.element));
    // The first frame that shows a curve is marked (time-to-first-frame benchmark).
    if (!this.firstFrameMarked && this.curves[0]!.object.visible) {
      this.firstFrameMarked = true;
      performance.mark('shape-splines:first-frame');
    }
  }

  /** The drawable objects (for tests that inspect GPU buffers). */
  objects(): Object3D[] {
    return [...this.curves.map((c) => c.object), this.polygon.object, this.net.object, this.comb.object, ...this.handles];
  }

  /**
   * Releases everything the view holds: its pending frame, observer, controls' listeners,
   * every geometry and material, the renderer and its WebGL context; returns what the
   * renderer still held once the scene was disposed (both 0: nothing leaked).
   */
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
