import type { EnvironmentImage } from './load-environment.js';

// One decoded image per URL for the page: two elements with the same `environment-image` get
// the same image object, so the GPU cache (keyed by it) prefilters it once for both. A load in
// flight is shared too (two elements in the markup ask at once); one element giving up on it
// (a newer value, leaving the page) does not abort it for the other, it only ignores the result.
// Decoded images are held weakly: once no element (and no renderer) uses one, it can go.

const inFlight = new Map<string, Promise<EnvironmentImage>>();
const decoded = new Map<string, WeakRef<EnvironmentImage>>();

/** The image at `url`, decoded once for the page while anything holds it. */
export function sharedEnvironmentImage(url: string, load: (url: string) => Promise<EnvironmentImage>): Promise<EnvironmentImage> {
  const kept = decoded.get(url)?.deref();
  if (kept) return Promise.resolve(kept);
  let loading = inFlight.get(url);
  if (!loading) {
    loading = load(url).then(
      (image) => {
        inFlight.delete(url);
        decoded.set(url, new WeakRef(image));
        return image;
      },
      (error: unknown) => {
        // A failure is not kept: the next element (or a retry) loads again.
        inFlight.delete(url);
        throw error;
      },
    );
    inFlight.set(url, loading);
  }
  return loading;
}
