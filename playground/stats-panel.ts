import type { PlanarMirrorElement } from '../src/index';

export const STATS_INTERVAL_MS = 500;

/** Live frame costs under the element, refreshed on an interval (not per frame). */
export function startStatsPanel(element: PlanarMirrorElement, output: HTMLElement): () => void {
  const update = (): void => {
    const stats = element.stats;
    if (!stats) {
      output.textContent = 'no frame yet';
      return;
    }
    output.textContent =
      `draw calls ${stats.drawCalls} (${stats.gatheredDraws} draws gathered into copies) · reflection passes ${stats.reflectionPasses} · ` +
      `triangles ${stats.triangles.toLocaleString('en-US')} · mirrors culled ${stats.mirrorsCulled} · ` +
      `objects culled ${stats.objectsCulled} · shadow map ${stats.shadowPasses ? 'drawn' : !element.disableShadows ? 'kept' : 'off'} · time ${element.time.toFixed(1)} s`;
  };
  update();
  const handle = window.setInterval(update, STATS_INTERVAL_MS);
  return () => window.clearInterval(handle);
}
