// WebGL2 enum values, so that render states can be frozen data at module level
// (WebGL2RenderingContext's static constants do not exist in Node or before a context exists).
export const GL_LESS = 0x0201;
export const GL_EQUAL = 0x0202;
export const GL_LEQUAL = 0x0203;
export const GL_NOTEQUAL = 0x0205;
export const GL_ALWAYS = 0x0207;

export const GL_KEEP = 0x1e00;
export const GL_INCR = 0x1e02;
export const GL_DECR = 0x1e03;

export const GL_CW = 0x0900;
export const GL_CCW = 0x0901;

export const GL_SRC_ALPHA = 0x0302;
export const GL_ONE_MINUS_SRC_ALPHA = 0x0303;
