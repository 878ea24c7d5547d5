import { mat4, vec3, vec4 } from 'gl-matrix';
import { mirrorBasis, OrbitCamera } from '../src/core';
import type { PlanarMirrorElement } from '../src/index';
import { archPoints } from '../site/examples/arch-points';

// The polygon editor: with shape="polygon", a handle over each corner of the element's own
// mirror, in the viewer, to drag along the mirror's plane; buttons to add and remove corners
// and to start from an arch. It edits only the `points` attribute (through `apply`, so a
// rejected outline, one that crosses itself, is reported and undone like any attribute).

const SVG = 'http://www.w3.org/2000/svg';

/** Applies one attribute; returns the element's error message, or null when accepted. */
type ApplyFn = (attribute: string, value: string | null) => string | null;

export class PolygonEditor {
  private readonly overlay: SVGSVGElement;
  private readonly camera = new OrbitCamera();
  private readonly viewProjection = mat4.create();
  private readonly inverse = mat4.create();
  private readonly frame = { center: vec3.create(), right: vec3.create(), up: vec3.create() };
  private corners: [number, number][] = [];
  private dragging = -1;

  constructor(
    private readonly element: PlanarMirrorElement,
    private readonly apply: ApplyFn,
    buttons: { add: HTMLButtonElement; remove: HTMLButtonElement; arch: HTMLButtonElement },
    private readonly changed: () => void,
  ) {
    this.overlay = document.createElementNS(SVG, 'svg');
    this.overlay.classList.add('polygon-overlay');
    this.overlay.setAttribute('aria-hidden', 'true');
    element.after(this.overlay);
    buttons.add.addEventListener('click', () => this.addCorner());
    buttons.remove.addEventListener('click', () => this.removeCorner());
    buttons.arch.addEventListener('click', () => {
      this.write(null, { shape: 'polygon', size: null, points: archPoints(3, 4) });
    });
    new MutationObserver(() => this.refresh()).observe(element, { attributes: true });
    new ResizeObserver(() => this.refresh()).observe(element);
    element.addEventListener('camera-change', () => this.refresh());
    this.refresh();
  }

  /** Redraws the handles where the corners are seen now (none unless the mirror is a polygon). */
  refresh(): void {
    const element = this.element;
    const plane = element.plane;
    // While a corner is dragged its handle keeps the pointer capture: move it, do not rebuild it.
    const handles = this.overlay.querySelectorAll('circle');
    const keep = this.dragging >= 0 && handles.length === this.corners.length;
    if (!keep) this.overlay.replaceChildren();
    const box = element.getBoundingClientRect();
    Object.assign(this.overlay.style, { left: `${element.offsetLeft}px`, top: `${element.offsetTop}px`, width: `${box.width}px`, height: `${box.height}px` });
    if (!plane || element.shape !== 'polygon' || box.width === 0) {
      this.overlay.replaceChildren();
      return;
    }
    const camera = this.camera;
    [camera.azimuth, camera.elevation, camera.distance] = element.cameraOrbit;
    vec3.copy(camera.target, element.cameraTarget as unknown as vec3);
    camera.update(box.width / box.height);
    mat4.multiply(this.viewProjection, camera.projection, camera.view);
    mat4.invert(this.inverse, this.viewProjection);
    mirrorBasis(this.frame.center, this.frame.right, this.frame.up, plane, element.up ?? undefined, element.center ?? undefined);
    const [w, h] = element.size;
    this.corners = element.points ?? [[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]];
    const projected = this.corners.map(([x, y]) => this.project(x, y, box.width, box.height));
    const outlinePoints = projected.filter((p) => p !== null).map((p) => p!.join(',')).join(' ');
    if (keep) {
      this.overlay.querySelector('polygon')?.setAttribute('points', outlinePoints);
      projected.forEach((point, index) => {
        if (!point) return;
        handles[index].setAttribute('cx', String(point[0]));
        handles[index].setAttribute('cy', String(point[1]));
      });
      return;
    }
    const outline = document.createElementNS(SVG, 'polygon');
    outline.setAttribute('points', outlinePoints);
    outline.classList.add('polygon-outline');
    this.overlay.append(outline);
    projected.forEach((point, index) => {
      if (!point) return;
      const handle = document.createElementNS(SVG, 'circle');
      handle.setAttribute('cx', String(point[0]));
      handle.setAttribute('cy', String(point[1]));
      handle.setAttribute('r', '6');
      handle.classList.add('polygon-handle');
      handle.dataset.corner = String(index);
      handle.addEventListener('pointerdown', (event) => this.startDrag(event, index));
      this.overlay.append(handle);
    });
  }

  private startDrag(event: PointerEvent, index: number): void {
    event.preventDefault();
    this.dragging = index;
    const target = event.currentTarget as Element;
    target.setPointerCapture(event.pointerId);
    const move = (e: PointerEvent) => {
      const point = this.unproject(e.clientX, e.clientY);
      if (!point) return;
      const corners = this.corners.map((c) => [...c] as [number, number]);
      corners[this.dragging] = point;
      this.write(corners);
    };
    const end = () => {
      this.dragging = -1;
      target.removeEventListener('pointermove', move as EventListener);
      this.refresh();
    };
    target.addEventListener('pointermove', move as EventListener);
    target.addEventListener('pointerup', end, { once: true });
    target.addEventListener('pointercancel', end, { once: true });
  }

  /** Splits the longest edge at its middle. */
  private addCorner(): void {
    if (this.element.shape !== 'polygon') this.write(null, { shape: 'polygon' });
    this.refresh();
    const c = this.corners;
    let longest = 0;
    let length = -1;
    for (let i = 0; i < c.length; i++) {
      const [a, b] = [c[i], c[(i + 1) % c.length]];
      const l = Math.hypot(b[0] - a[0], b[1] - a[1]);
      if (l > length) [longest, length] = [i, l];
    }
    const [a, b] = [c[longest], c[(longest + 1) % c.length]];
    this.write([...c.slice(0, longest + 1), [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], ...c.slice(longest + 1)]);
  }

  private removeCorner(): void {
    if (this.corners.length > 3) this.write(this.corners.slice(0, -1));
  }

  /** Writes `corners` as the points attribute (and any other attributes given first). */
  private write(corners: [number, number][] | null, attributes: Record<string, string | null> = {}): void {
    for (const [name, value] of Object.entries(attributes)) this.apply(name, value);
    if (corners) this.apply('points', corners.map(([x, y]) => `${round(x)} ${round(y)}`).join(', '));
    this.changed();
    if (this.dragging < 0) this.refresh();
  }

  /** Mirror-frame (x, y) to CSS pixels in the element, or null behind the camera. */
  private project(x: number, y: number, width: number, height: number): [number, number] | null {
    const { center, right, up } = this.frame;
    const p = vec4.fromValues(center[0] + x * right[0] + y * up[0], center[1] + x * right[1] + y * up[1], center[2] + x * right[2] + y * up[2], 1);
    vec4.transformMat4(p, p, this.viewProjection);
    if (p[3] <= 0) return null;
    return [((p[0] / p[3]) * 0.5 + 0.5) * width, (0.5 - (p[1] / p[3]) * 0.5) * height];
  }

  /** The mirror-frame point under the pointer on the mirror's plane, or null if the ray misses it. */
  private unproject(clientX: number, clientY: number): [number, number] | null {
    const box = this.element.getBoundingClientRect();
    const nx = ((clientX - box.left) / box.width) * 2 - 1;
    const ny = 1 - ((clientY - box.top) / box.height) * 2;
    const near = vec4.transformMat4(vec4.create(), [nx, ny, -1, 1], this.inverse);
    const far = vec4.transformMat4(vec4.create(), [nx, ny, 1, 1], this.inverse);
    const a = vec3.fromValues(near[0] / near[3], near[1] / near[3], near[2] / near[3]);
    const b = vec3.fromValues(far[0] / far[3], far[1] / far[3], far[2] / far[3]);
    const plane = this.element.plane;
    if (!plane) return null;
    const da = plane[0] * a[0] + plane[1] * a[1] + plane[2] * a[2] + plane[3];
    const db = plane[0] * b[0] + plane[1] * b[1] + plane[2] * b[2] + plane[3];
    if (da === db || da * db > 0) return null;
    const hit = vec3.lerp(vec3.create(), a, b, da / (da - db));
    const offset = vec3.subtract(hit, hit, this.frame.center);
    return [vec3.dot(offset, this.frame.right), vec3.dot(offset, this.frame.up)];
  }
}

function round(value: number): number {
  return Math.round(value * 1000) / 1000 + 0;
}
