import type { StatusLine } from './status-line';

/** What a dropped file is used for, told by its name (a browser gives .hdr no MIME type). */
export type DroppedKind = 'environment' | 'model';

const KINDS: readonly [RegExp, DroppedKind][] = [
  [/\.(hdr|png|jpe?g|webp|avif)$/i, 'environment'],
  [/\.(glb|gltf)$/i, 'model'],
];

/**
 * Lets a user drop a file of their own onto the viewer: an equirectangular image (.hdr, PNG,
 * JPEG) becomes the environment, a .glb the model. The file is read from a blob: URL, so
 * nothing leaves the page; each URL is revoked once the next file of its kind replaces it.
 */
export class FileDrop {
  private readonly urls = new Map<DroppedKind, string>();

  constructor(
    target: HTMLElement,
    status: StatusLine,
    use: (kind: DroppedKind, url: string, file: File) => void,
  ) {
    target.addEventListener('dragover', (event) => {
      if (!event.dataTransfer?.types.includes('Files')) return;
      event.preventDefault();
      event.dataTransfer.dropEffect = 'copy';
      target.classList.add('dropping');
    });
    target.addEventListener('dragleave', () => target.classList.remove('dropping'));
    target.addEventListener('drop', (event) => {
      target.classList.remove('dropping');
      const file = event.dataTransfer?.files[0];
      if (!file) return;
      event.preventDefault();
      const kind = KINDS.find(([pattern]) => pattern.test(file.name))?.[1];
      if (!kind) {
        status.error(`Dropped ${JSON.stringify(file.name)}: drop an .hdr, PNG or JPEG (an environment) or a .glb (a model).`);
        return;
      }
      const previous = this.urls.get(kind);
      const url = URL.createObjectURL(file);
      this.urls.set(kind, url);
      use(kind, url, file);
      if (previous) URL.revokeObjectURL(previous);
    });
  }
}
