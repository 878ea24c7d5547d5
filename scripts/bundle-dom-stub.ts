// What lit's Node builds import from @lit-labs/ssr-dom-shim, for the no-build bundle only
// (vite.bundle.config.ts): just enough for the bundle to be imported where there is no DOM.
// lit takes the browser's own HTMLElement and customElements wherever they exist, so in a
// page none of this runs; the full shim (22 kB, for rendering on a server) is not needed to
// import the module, define nothing and export the classes.

/** The base class when there is no HTMLElement: nothing can be constructed from it outside a DOM. */
export const HTMLElement = class {} as unknown as typeof globalThis.HTMLElement;

/** A registry that holds nothing: `customElements.define` outside a DOM is a no-op. */
export const customElements = {
  define(): void {},
  get(): undefined {
    return undefined;
  },
  whenDefined(): Promise<never> {
    return new Promise<never>(() => {});
  },
} as unknown as CustomElementRegistry;
