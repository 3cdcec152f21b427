/**
 * The orientation view: a small asymmetric rigid body (built from three.js primitives, with
 * its own axes) turned by a unit quaternion q(t) of the curve — orientation use, so q and −q
 * give the same pose — and a player (play / pause / scrub / speed) that drives it.
 *
 * To edit a keyframe the figure attaches three's `TransformControls` in rotate mode to the
 * body: turning the gizmo rotates the body, and the figure writes its quaternion back into
 * the keyframe (with the sign nearest the old keyframe, so the curve on S³ does not jump to
 * the antipodal point).
 */
import {
  AmbientLight,
  AxesHelper,
  BoxGeometry,
  Color,
  ConeGeometry,
  CylinderGeometry,
  DirectionalLight,
  GridHelper,
  Group,
  Mesh,
  MeshStandardMaterial,
  PerspectiveCamera,
  Scene,
  SphereGeometry,
  WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { TransformControls } from 'three/addons/controls/TransformControls.js';
import { FrameTask } from '../ui/frameTask';
import { releaseRenderer, type GpuMemory } from './dispose';
import { t } from '../i18n';
import type { CameraState } from '../state/schema';
import { orbitCameraState, setOrbitCamera } from './orbitCamera';

export interface BodyEvents {
  /** The gizmo turned the body to q = [w, x, y, z] (during the drag). */
  onRotate(w: number, x: number, y: number, z: number): void;
  /** The gizmo was released. */
  onRotateEnd(): void;
  /** The user finished orbiting the camera (its new position and target). */
  onCameraCommit?(camera: CameraState): void;
}

/** Builds the body: fuselage, nose, a fin on top and a single wing on one side (so no mirror symmetry). */
function buildBody(): Group {
  const body = new Group();
  body.name = 'rigid-body';
  const mat = (c: number): MeshStandardMaterial => new MeshStandardMaterial({ color: c, roughness: 0.55, metalness: 0.05 });
  const hull = new Mesh(new BoxGeometry(1.3, 0.34, 0.42), mat(0x94a3b8));
  const nose = new Mesh(new ConeGeometry(0.24, 0.5, 24), mat(0xdc2626));
  nose.rotation.z = -Math.PI / 2; // the cone's axis (y) along +x
  nose.position.x = 0.9;
  const fin = new Mesh(new BoxGeometry(0.32, 0.5, 0.05), mat(0xf59e0b));
  fin.position.set(-0.5, 0.42, 0);
  const wing = new Mesh(new BoxGeometry(0.46, 0.05, 0.85), mat(0x16a34a));
  wing.position.set(0.05, 0, 0.63);
  const pod = new Mesh(new CylinderGeometry(0.07, 0.07, 0.3, 16), mat(0x2563eb));
  pod.rotation.z = Math.PI / 2;
  pod.position.set(0.1, -0.08, 1.02);
  const eye = new Mesh(new SphereGeometry(0.07, 16, 12), mat(0x111827));
  eye.position.set(0.55, 0.19, -0.12);
  const axes = new AxesHelper(1.35);
  axes.name = 'body-axes';
  body.add(hull, nose, fin, wing, pod, eye, axes);
  return body;
}

export class BodyView {
  readonly renderer: WebGLRenderer;
  readonly scene = new Scene();
  readonly camera = new PerspectiveCamera(40, 1, 0.05, 100);
  readonly body = buildBody();
  readonly gizmo: TransformControls;
  private readonly orbit: OrbitControls;
  private readonly resizeObserver: ResizeObserver;
  /** The render, once per animation frame however often it is requested. */
  private readonly renderTask = new FrameTask(() => this.renderNow());
  private editing = false;

  constructor(
    private readonly container: HTMLElement,
    events: BodyEvents,
  ) {
    this.renderer = new WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setClearColor(new Color('#f8fafc'));
    this.renderer.domElement.setAttribute('aria-label', t('s3.figure.bodyCanvas'));
    this.renderer.domElement.tabIndex = 0;
    container.appendChild(this.renderer.domElement);
    this.camera.position.set(4.4, 3.2, 5.8);
    this.scene.add(new AmbientLight(0xffffff, 1.4));
    const sun = new DirectionalLight(0xffffff, 2);
    sun.position.set(3, 6, 4);
    this.scene.add(sun);
    const ground = new GridHelper(4, 8, 0xcbd5e1, 0xe2e8f0);
    ground.position.y = -1.3;
    const world = new AxesHelper(0.5);
    world.position.set(-1.8, -1.3, -1.8);
    this.scene.add(ground, world, this.body);

    this.orbit = new OrbitControls(this.camera, this.renderer.domElement);
    this.orbit.enableDamping = false;
    this.orbit.enablePan = false;
    this.orbit.addEventListener('change', () => this.requestRender());
    this.orbit.addEventListener('end', () => events.onCameraCommit?.(this.cameraState()));

    this.gizmo = new TransformControls(this.camera, this.renderer.domElement);
    this.gizmo.setMode('rotate');
    this.gizmo.setSize(0.9);
    this.gizmo.addEventListener('dragging-changed', (e) => {
      this.orbit.enabled = !e.value;
      if (!e.value) events.onRotateEnd();
    });
    this.gizmo.addEventListener('objectChange', () => {
      const q = this.body.quaternion;
      events.onRotate(q.w, q.x, q.y, q.z);
    });
    this.gizmo.addEventListener('change', () => this.requestRender());
    this.scene.add(this.gizmo.getHelper());

    this.resizeObserver = new ResizeObserver(() => this.resize());
    this.resizeObserver.observe(container);
    this.resize();
  }

  private resize(): void {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.renderNow();
  }

  /** Turns the body by the unit quaternion (w, x, y, z) (normalised; sign-insensitive). */
  setOrientation(w: number, x: number, y: number, z: number): void {
    this.body.quaternion.set(x, y, z, w).normalize();
    this.requestRender();
  }

  /** The camera: position and orbit target. */
  cameraState(): CameraState {
    return orbitCameraState(this.camera, this.orbit);
  }

  /** Moves the camera (e.g. to the one a link carries). */
  setCamera(c: CameraState): void {
    setOrbitCamera(this.camera, this.orbit, c);
    this.requestRender();
  }

  /** The body's orientation [w, x, y, z]. */
  orientation(): [number, number, number, number] {
    const q = this.body.quaternion;
    return [q.w, q.x, q.y, q.z];
  }

  /** Shows the rotate gizmo on the body (keyframe editing) or hides it. */
  setEditing(on: boolean): void {
    if (on === this.editing) return;
    this.editing = on;
    if (on) this.gizmo.attach(this.body);
    else this.gizmo.detach();
    this.requestRender();
  }

  get isEditing(): boolean {
    return this.editing;
  }

  requestRender(): void {
    this.renderTask.schedule();
  }

  renderNow(): void {
    this.renderer.render(this.scene, this.camera);
  }

  /** Releases the view (as `R3View.dispose`): frame, observer, controls, GPU resources, context. */
  dispose(): GpuMemory {
    this.renderTask.cancel();
    this.resizeObserver.disconnect();
    this.gizmo.detach();
    this.gizmo.dispose();
    this.orbit.dispose();
    const left = releaseRenderer(this.renderer, this.scene);
    this.scene.clear();
    return left;
  }
}

/** Seconds for one pass through the curve at speed 1. */
export const LOOP_SECONDS = 6;

/**
 * The player: advances t ∈ [0, 1] (a fraction of the curve's domain) in a
 * requestAnimationFrame loop while playing, wrapping at 1; `onFrame` is called with the new t.
 * Allocates nothing per frame.
 */
export class Player {
  private frame = 0;
  private last = 0;
  t = 0;
  speed = 1;

  constructor(private readonly onFrame: (t: number) => void) {}

  get playing(): boolean {
    return this.frame !== 0;
  }

  play(): void {
    if (this.frame) return;
    this.last = performance.now();
    this.frame = requestAnimationFrame(this.tick);
  }

  pause(): void {
    if (this.frame) cancelAnimationFrame(this.frame);
    this.frame = 0;
  }

  private readonly tick = (now: number): void => {
    // Real time, but no jump after the tab was hidden (rAF pauses there).
    const dt = Math.min(0.25, Math.max(0, (now - this.last) / 1000));
    this.last = now;
    this.t = (this.t + (dt * this.speed) / LOOP_SECONDS) % 1;
    this.onFrame(this.t);
    this.frame = requestAnimationFrame(this.tick);
  };
}

/** True when the user asks for reduced motion (then nothing plays by itself). */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}
