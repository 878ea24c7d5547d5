import type { CameraRig } from './camera-rig.js';

const KEY_STEP_DEGREES = 5;
const KEY_ZOOM = 1.1;
const DRAG_DEGREES_PER_PIXEL = 0.4;

/**
 * Orbit controls on an element: drag (mouse, pen, one finger sideways: the element's
 * `touch-action: pan-y` leaves vertical swipes to the page) to orbit, wheel or pinch to zoom
 * unless `zoom` is off (then the wheel scrolls the page), arrow keys and +/- when focused. They
 * move the rig's goal, within its limits, and call `onChange` after.
 */
export class CameraControls {
  /** Zoom with the wheel, pinch and +/- (`disable-zoom` turns it off). */
  private zoom = true;
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private pinchDistance = 0;

  constructor(
    private readonly target: HTMLElement,
    private readonly rig: CameraRig,
    private readonly onChange: () => void,
  ) {
    target.addEventListener('pointerdown', this.onPointerDown);
    target.addEventListener('pointermove', this.onPointerMove);
    target.addEventListener('pointerup', this.onPointerUp);
    target.addEventListener('pointercancel', this.onPointerUp);
    // Not passive: a wheel that zooms must not also scroll the page.
    target.addEventListener('wheel', this.onWheel, { passive: false });
    target.addEventListener('keydown', this.onKeyDown);
  }

  /** Turns zooming on or off; without it no wheel listener is left to hold up the page's scrolling. */
  setZoom(zoom: boolean): void {
    if (zoom === this.zoom) return;
    this.zoom = zoom;
    if (zoom) this.target.addEventListener('wheel', this.onWheel, { passive: false });
    else this.target.removeEventListener('wheel', this.onWheel);
  }

  dispose(): void {
    const t = this.target;
    t.removeEventListener('pointerdown', this.onPointerDown);
    t.removeEventListener('pointermove', this.onPointerMove);
    t.removeEventListener('pointerup', this.onPointerUp);
    t.removeEventListener('pointercancel', this.onPointerUp);
    t.removeEventListener('wheel', this.onWheel);
    t.removeEventListener('keydown', this.onKeyDown);
    this.pointers.clear();
    this.rig.held = false;
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    this.pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    this.target.setPointerCapture?.(event.pointerId);
    this.rig.held = true;
    if (this.pointers.size === 2) this.pinchDistance = this.currentPinchDistance();
  };

  private readonly onPointerMove = (event: PointerEvent): void => {
    const last = this.pointers.get(event.pointerId);
    if (!last) return;
    const dx = event.clientX - last.x;
    const dy = event.clientY - last.y;
    last.x = event.clientX;
    last.y = event.clientY;
    if (this.pointers.size === 1) {
      this.rotate(-dx * DRAG_DEGREES_PER_PIXEL, dy * DRAG_DEGREES_PER_PIXEL);
    } else if (this.pointers.size === 2) {
      const distance = this.currentPinchDistance();
      if (this.pinchDistance > 0 && distance > 0) this.zoomBy(this.pinchDistance / distance);
      this.pinchDistance = distance;
    }
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    this.pointers.delete(event.pointerId);
    this.pinchDistance = 0;
    this.rig.held = this.pointers.size > 0;
  };

  private readonly onWheel = (event: WheelEvent): void => {
    event.preventDefault();
    this.zoomBy(Math.exp(Math.max(-100, Math.min(100, event.deltaY)) * 0.002));
  };

  private readonly onKeyDown = (event: KeyboardEvent): void => {
    switch (event.key) {
      case 'ArrowLeft':
        this.rotate(-KEY_STEP_DEGREES, 0);
        break;
      case 'ArrowRight':
        this.rotate(KEY_STEP_DEGREES, 0);
        break;
      case 'ArrowUp':
        this.rotate(0, KEY_STEP_DEGREES);
        break;
      case 'ArrowDown':
        this.rotate(0, -KEY_STEP_DEGREES);
        break;
      case '+':
      case '=':
        if (!this.zoom) return;
        this.zoomBy(1 / KEY_ZOOM);
        break;
      case '-':
        if (!this.zoom) return;
        this.zoomBy(KEY_ZOOM);
        break;
      default:
        return;
    }
    event.preventDefault();
  };

  private rotate(azimuthDegrees: number, elevationDegrees: number): void {
    const k = this.rig.orbitSensitivity;
    this.rig.rotate(azimuthDegrees * k, elevationDegrees * k);
    this.rig.interacted();
    this.onChange();
  }

  private zoomBy(factor: number): void {
    if (!this.zoom) return;
    this.rig.zoom(factor);
    this.rig.interacted();
    this.onChange();
  }

  private currentPinchDistance(): number {
    const [a, b] = [...this.pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }
}
