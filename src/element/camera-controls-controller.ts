import type { ReactiveController, ReactiveControllerHost } from 'lit';
import { CameraControls } from './camera-controls.js';
import type { CameraRig, Orbit } from './camera-rig.js';
import type { PlanarMirrorCameraChangeDetail } from './events.js';

/** After the last move, the camera's new view is announced this much later (a drag is announced once). */
const ANNOUNCE_DELAY_MS = 500;
const CHANGE_DETAIL: Readonly<PlanarMirrorCameraChangeDetail> = Object.freeze({ source: 'user-interaction' });

/**
 * `camera-controls` and `disable-zoom`: attaches the {@link CameraControls} while the element is
 * connected and has them, makes the element focusable, describes the controls to assistive
 * technology (the canvas's accessible description) and announces the camera's new view politely
 * once the user stopped moving it. Fires `camera-change` after each move.
 */
export class CameraControlsController implements ReactiveController {
  /** `camera-controls`, and the zoom `disable-zoom` leaves (the attribute table gives their defaults). */
  enabled = false;
  zoom = true;
  private controls: CameraControls | null = null;
  /** The live region's text: the view after the last move ('' until one). */
  announcement = '';
  private announceTimer: ReturnType<typeof setTimeout> | 0 = 0;

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement & { requestRender(): void },
    private readonly rig: CameraRig,
  ) {
    host.addController(this);
  }

  setEnabled(enabled: boolean): void {
    this.set(enabled, this.zoom);
  }

  setZoom(zoom: boolean): void {
    this.set(this.enabled, zoom);
  }

  hostConnected(): void {
    this.update();
  }

  hostDisconnected(): void {
    this.update();
  }

  /** The canvas's accessible description while the controls are on. */
  get instructions(): string {
    const zoom = this.zoom ? '; scroll, pinch or press + and − to zoom' : '';
    return `Drag, swipe sideways or use the arrow keys to turn the camera${zoom}.`;
  }

  /** Attaches or detaches the controls as the element's state says (connected or not). */
  private update(): void {
    const wanted = this.enabled && this.host.isConnected;
    if (wanted && !this.controls) {
      this.controls = new CameraControls(this.host, this.rig, this.onChange);
      if (!this.host.hasAttribute('tabindex')) this.host.tabIndex = 0;
    } else if (!wanted && this.controls) {
      this.controls.dispose();
      this.controls = null;
      clearTimeout(this.announceTimer);
      if (this.host.getAttribute('tabindex') === '0') this.host.removeAttribute('tabindex');
    }
    this.controls?.setZoom(this.zoom);
  }

  private set(enabled: boolean, zoom: boolean): void {
    const described = enabled !== this.enabled || zoom !== this.zoom;
    this.enabled = enabled;
    this.zoom = zoom;
    this.update();
    if (described) this.host.requestUpdate();
  }

  private readonly onChange = (): void => {
    this.host.requestRender();
    this.host.dispatchEvent(new CustomEvent<PlanarMirrorCameraChangeDetail>('camera-change', { detail: CHANGE_DETAIL }));
    clearTimeout(this.announceTimer);
    this.announceTimer = setTimeout(this.announce, ANNOUNCE_DELAY_MS);
  };

  private readonly announce = (): void => {
    this.announceTimer = 0;
    this.announcement = describeView(this.rig.goal);
    this.host.requestUpdate();
  };
}

const SIDES = ['front', 'front right', 'right', 'back right', 'back', 'back left', 'left', 'front left'];

/** The view in words: "View from the front right, above, 9.0 units away". */
export function describeView(orbit: Readonly<Orbit>): string {
  // Azimuth 0 looks from +Z (the front), 90 from +X (the right).
  const sector = Math.round((((orbit.azimuth % 360) + 360) % 360) / 45) % 8;
  const height = orbit.elevation > 30 ? 'above' : orbit.elevation < -10 ? 'below' : 'eye level';
  return `View from the ${SIDES[sector]}, ${height === 'eye level' ? 'at eye level' : height}, ${orbit.distance.toFixed(1)} units away`;
}
