import { css } from 'lit';

/**
 * `<planar-mirror>`'s shadow styles. A block box by default (as the docs show it), 300 x 150
 * as a canvas is. Without camera-controls the canvas leaves touch to the page (the browser's
 * own `touch-action: auto`); with them, `pan-y` keeps vertical swipes for the page's scrolling
 * and gives horizontal drags and pinches to the controls, as model-viewer does.
 */
export const PLANAR_MIRROR_STYLES = css`
  :host {
    display: block;
    position: relative;
    width: 300px;
    height: 150px;
    contain: content;
  }
  :host(:focus-visible) {
    outline: var(--planar-mirror-focus-ring, 2px solid #4c9ffe);
    outline-offset: 2px;
  }
  .frame {
    position: relative;
    width: 100%;
    height: 100%;
  }
  canvas {
    display: block;
    width: 100%;
    height: 100%;
  }
  /* The page's shared WebGL canvas while this element is the one on screen: over the element's
     own canvas, which keeps the role, the label and the pointer. */
  canvas.presented {
    position: absolute;
    inset: 0;
    pointer-events: none;
  }
  :host([camera-controls]) canvas {
    cursor: grab;
    touch-action: pan-y;
  }
  /* Both lie over the scene, centred, letting the pointer through to the canvas. */
  .poster,
  .interaction-prompt {
    position: absolute;
    inset: 0;
    display: flex;
    align-items: center;
    justify-content: center;
    pointer-events: none;
  }
  .poster img {
    width: 100%;
    height: 100%;
    object-fit: contain;
  }
  .announcer {
    position: absolute;
    width: 1px;
    height: 1px;
    overflow: hidden;
    clip-path: inset(50%);
    white-space: nowrap;
  }
  .hotspots {
    position: absolute;
    inset: 0;
    overflow: hidden;
    pointer-events: none;
  }
  .hotspot {
    position: absolute;
    left: 0;
    top: 0;
    pointer-events: auto;
    opacity: var(--min-hotspot-opacity, 0.25);
    transition: opacity 0.3s;
  }
  .hotspot[data-visible] {
    opacity: var(--max-hotspot-opacity, 1);
  }
  /* Centred on its point. */
  .hotspot > slot::slotted(*) {
    display: block;
    transform: translate(-50%, -50%);
  }
  .interaction-prompt {
    color: rgba(255, 255, 255, 0.9);
    filter: drop-shadow(0 1px 2px rgba(0, 0, 0, 0.6));
  }
  .interaction-prompt > slot > svg {
    animation: planar-mirror-sway 2.5s ease-in-out infinite;
  }
  @keyframes planar-mirror-sway {
    0%, 100% { transform: translateX(0); }
    25% { transform: translateX(-24px); }
    75% { transform: translateX(24px); }
  }
  @media (prefers-reduced-motion: reduce) {
    .interaction-prompt > slot > svg {
      animation: none;
    }
  }
  .frame[hidden],
  .interaction-prompt[hidden],
  .poster[hidden],
  .fallback[hidden] {
    display: none;
  }
`;
