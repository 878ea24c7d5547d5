import { MAX_CAMERA_DISTANCE } from '../limits.js';

/** The orbit the controls move: degrees, degrees, units. */
export interface Orbit {
  azimuth: number;
  elevation: number;
  distance: number;
}

const KEY_STEP_DEGREES = 5;
const KEY_ZOOM = 1.1;
const DRAG_DEGREES_PER_PIXEL = 0.4;

/**
 * Orbit controls on an element: drag (mouse, pen, one finger) to orbit, wheel or pinch to zoom,
 * arrow keys and +/- when focused. Calls `onChange` after changing the orbit.
 */
export class CameraControls {
  private readonly pointers = new Map<number, { x: number; y: number }>();
  private pinchDistance = 0;

  constructor(
    private readonly target: HTMLElement,
    private readonly orbit: Orbit,
    private readonly onChange: () => void,
  ) {
    target.addEventListener('pointerdown', this.onPointerDown);
    target.addEventListener('pointermove', this.onPointerMove);
    target.addEventListener('pointerup', this.onPointerUp);
    target.addEventListener('pointercancel', this.onPointerUp);
    target.addEventListener('wheel', this.onWheel, { passive: false });
    target.addEventListener('keydown', this.onKeyDown);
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
  }

  private readonly onPointerDown = (event: PointerEvent): void => {
    this.pointers.set(event.pointerId, { x: event.clientX, y: event.clientY });
    this.target.setPointerCapture?.(event.pointerId);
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
      if (this.pinchDistance > 0 && distance > 0) this.zoom(this.pinchDistance / distance);
      this.pinchDistance = distance;
    }
  };

  private readonly onPointerUp = (event: PointerEvent): void => {
    this.pointers.delete(event.pointerId);
    this.pinchDistance = 0;
  };

  private readonly onWheel = (event: WheelEvent): void => {
    event.preventDefault();
    this.zoom(Math.exp(Math.max(-100, Math.min(100, event.deltaY)) * 0.002));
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
        this.zoom(1 / KEY_ZOOM);
        break;
      case '-':
        this.zoom(KEY_ZOOM);
        break;
      default:
        return;
    }
    event.preventDefault();
  };

  private rotate(azimuthDegrees: number, elevationDegrees: number): void {
    const orbit = this.orbit;
    orbit.azimuth = (((orbit.azimuth + azimuthDegrees) % 360) + 360) % 360;
    orbit.elevation = Math.max(-89, Math.min(89, orbit.elevation + elevationDegrees));
    this.onChange();
  }

  private zoom(factor: number): void {
    // Out to the furthest distance camera-orbit accepts, so the two agree.
    this.orbit.distance = Math.max(0.5, Math.min(MAX_CAMERA_DISTANCE, this.orbit.distance * factor));
    this.onChange();
  }

  private currentPinchDistance(): number {
    const [a, b] = [...this.pointers.values()];
    return a && b ? Math.hypot(a.x - b.x, a.y - b.y) : 0;
  }
}
