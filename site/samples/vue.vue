<!-- Vue 3: tell the compiler these tags are custom elements (vite.config.js):
     vue({ template: { compilerOptions: { isCustomElement: (tag) => tag === 'planar-mirror' || tag === 'mirror-surface' } } })
-->
<script setup>
import { ref } from 'vue';
import 'planar-mirror';

const alpha = ref(0.35);
const lastError = ref('');
// `.prop` binds a DOM property instead of an attribute (arrays stay arrays).
const plane = [0, 1, 0, 0];
</script>

<template>
  <planar-mirror
    camera-controls
    :alpha="alpha"
    :plane.prop="plane"
    recursion="2"
    style="width: 640px; height: 400px"
    @load="lastError = ''"
    @error="lastError = $event.detail.message"
  >
    <mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0" />
    <p>This view needs WebGL2.</p>
  </planar-mirror>
  <input v-model.number="alpha" type="range" min="0" max="1" step="0.05" />
  <p v-if="lastError">{{ lastError }}</p>
</template>
