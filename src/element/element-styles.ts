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
  .poster {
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
  .frame[hidden],
  .poster[hidden],
  .fallback[hidden] {
    display: none;
  }
`;
