// React: custom elements are tags in JSX. React 19 sets properties (arrays too) and listens to
// custom events directly; the ref below works in every version.
import { useEffect, useRef } from 'react';
import 'planar-mirror';

export function MirrorView({ alpha = 0.35, onRenderError }) {
  const ref = useRef(null);

  useEffect(() => {
    const element = ref.current;
    element.plane = [0, 1, 0, 0]; // a property, not a string attribute
    element.alpha = alpha;
  }, [alpha]);

  useEffect(() => {
    const element = ref.current;
    const onError = (event) => onRenderError?.(event.detail); // { type, message, attribute?, value? }
    element.addEventListener('error', onError);
    return () => element.removeEventListener('error', onError);
  }, [onRenderError]);

  return (
    <planar-mirror ref={ref} camera-controls recursion={2} style={{ width: 640, height: 400 }}>
      <mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0" />
      <p>This view needs WebGL2.</p>
    </planar-mirror>
  );
}

// TypeScript: the package ships JSX types generated from its custom-elements.json; import them
// once (or list "planar-mirror/types/react" in tsconfig's "types"), and every attribute,
// property and event is typed: alpah="0.3" or loading="later" is an error.
//   /// <reference types="planar-mirror/types/react" />
