/** Every error planar-mirror throws carries this prefix, so a console line names its source. */
export const ERROR_PREFIX = 'planar-mirror:';

/** An error thrown at one of planar-mirror's public edges (a parser, a loader, the GL layer). */
export class PlanarMirrorError extends Error {
  constructor(message: string) {
    super(`${ERROR_PREFIX} ${message}`);
    this.name = 'PlanarMirrorError';
  }
}

/** The message of anything thrown, without our prefix (for a caller that adds context of its own). */
export function messageOf(error: unknown): string {
  const message = error instanceof Error ? error.message : String(error);
  return message.startsWith(ERROR_PREFIX) ? message.slice(ERROR_PREFIX.length).trimStart() : message;
}
