(function(){const t=document.createElement("link").relList;if(t&&t.supports&&t.supports("modulepreload"))return;for(const o of document.querySelectorAll('link[rel="modulepreload"]'))r(o);new MutationObserver(o=>{for(const i of o)if(i.type==="childList")for(const a of i.addedNodes)a.tagName==="LINK"&&a.rel==="modulepreload"&&r(a)}).observe(document,{childList:!0,subtree:!0});function n(o){const i={};return o.integrity&&(i.integrity=o.integrity),o.referrerPolicy&&(i.referrerPolicy=o.referrerPolicy),o.crossOrigin==="use-credentials"?i.credentials="include":o.crossOrigin==="anonymous"?i.credentials="omit":i.credentials="same-origin",i}function r(o){if(o.ep)return;o.ep=!0;const i=n(o);fetch(o.href,i)}})();const Y=(e,t)=>e[0]*t[0]+e[1]*t[1]+e[2]*t[2],Ye=(e,t)=>[e[0]+t[0],e[1]+t[1],e[2]+t[2]],ce=(e,t)=>[e[0]*t,e[1]*t,e[2]*t],_e=(e,t)=>[e[1]*t[2]-e[2]*t[1],e[2]*t[0]-e[0]*t[2],e[0]*t[1]-e[1]*t[0]],Ke=e=>Math.sqrt(Y(e,e));function Je(e){const t=Ke(e);return t>0?ce(e,1/t):[0,0,1]}function Ie(){return[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}function Qe(e,t){const n=Ie();for(let r=0;r<4;r++)for(let o=0;o<4;o++){let i=0;for(let a=0;a<4;a++)i+=e[r][a]*t[a][o];n[r][o]=i}return n}function B(e){const t=new Float32Array(16);for(let n=0;n<4;n++)for(let r=0;r<4;r++)t[4*n+r]=e[r][n];return t}function Ze(e){return[[e[0],e[1],e[2]],[e[3],e[4],e[5]],[e[6],e[7],e[8]]]}function Se(e){return[0,1,2].map(t=>[0,1,2].map(n=>e[n][t]))}function Ne(e){const t=e[0][0],n=e[0][1],r=e[0][2],o=e[1][0],i=e[1][1],a=e[1][2],s=e[2][0],c=e[2][1],l=e[2][2],d=i*l-a*c,m=-(o*l-a*s),g=o*c-i*s,h=t*d+n*m+r*g,p=h!==0?1/h:0;return[[d*p,m*p,g*p,0],[-(n*l-r*c)*p,(t*l-r*s)*p,-(t*c-n*s)*p,0],[(n*a-r*i)*p,-(t*a-r*o)*p,(t*i-n*o)*p,0],[0,0,0,1]]}const Ce=()=>({yawDeg:0,pitchDeg:0,zoom:1,fovDeg:40});function et(e,t,n,r,o){const i=Math.max(r,1)/Math.max(o,1),a=Math.min(Math.max(e.fovDeg,1),170),s=Math.tan(a*Math.PI/360),c=i<1?s*i:s,l=Math.max(n,1e-6),d=c/Math.sqrt(1+c*c),m=Math.max(1.1*l/d*e.zoom,1e-6),g=e.yawDeg*Math.PI/180,h=Math.min(Math.max(e.pitchDeg,-89.9),89.9)*Math.PI/180,p=[Math.cos(h)*Math.sin(g),Math.sin(h),Math.cos(h)*Math.cos(g)],b=Ye(t,ce(p,m)),w=ce(p,-1),E=Je(_e(w,[0,1,0])),_=_e(E,w),y=(m+l)*1.01+.001,A=Math.max(m-l,y*1e-4)*.99;return{eye:b,right:E,up:_,forward:w,fovYDeg:a,aspect:i,near:A,far:y}}function tt(e){const{right:t,up:n,forward:r,eye:o}=e;return[[t[0],t[1],t[2],-Y(t,o)],[n[0],n[1],n[2],-Y(n,o)],[-r[0],-r[1],-r[2],Y(r,o)],[0,0,0,1]]}function nt(e){const t=1/Math.tan(e.fovYDeg*Math.PI/360),n=e.near,r=e.far;return[[t/e.aspect,0,0,0],[0,t,0,0],[0,0,r/(n-r),n*r/(n-r)],[0,0,-1,0]]}const Be=[1,1,1,1];function rt(e=96){const t=Math.max(2,Math.floor(e/2)),n=Math.max(3,e),r=(t+1)*(n+1),o=new Float32Array(3*r),i=new Float32Array(2*r);let a=0;for(let l=0;l<=t;l++){const d=Math.PI*l/t;for(let m=0;m<=n;m++){const g=2*Math.PI*m/n;o.set([Math.sin(d)*Math.sin(g),Math.cos(d),Math.sin(d)*Math.cos(g)],3*a),i.set([m/n,l/t],2*a),a++}}const s=Fe(t,n);return{name:"sphere",parts:[{positions:o,normals:o.slice(),uvs:i,indices:s,baseColor:Be}],center:[0,0,0],radius:1}}function ot(e=96){const t=Math.max(3,Math.floor(e/2)),n=Math.max(3,e),r=.7,o=.3,i=(t+1)*(n+1),a=new Float32Array(3*i),s=new Float32Array(3*i),c=new Float32Array(2*i);let l=0;for(let m=0;m<=t;m++){const g=-(2*Math.PI*m)/t;for(let h=0;h<=n;h++){const p=2*Math.PI*h/n,b=[Math.cos(g)*Math.sin(p),Math.sin(g),Math.cos(g)*Math.cos(p)];a.set([(r+o*Math.cos(g))*Math.sin(p),o*Math.sin(g),(r+o*Math.cos(g))*Math.cos(p)],3*l),s.set(b,3*l),c.set([h/n,m/t],2*l),l++}}return{name:"torus",parts:[{positions:a,normals:s,uvs:c,indices:Fe(t,n),baseColor:Be}],center:[0,0,0],radius:1}}function Fe(e,t){const n=new Uint32Array(6*e*t);let r=0;for(let o=0;o<e;o++)for(let i=0;i<t;i++){const a=o*(t+1)+i,s=a+1,c=a+t+1,l=c+1;n.set([a,c,s,s,c,l],r),r+=6}return n}const it={linear:0,reinhard:1,aces:2},Q=2,Le=1;function Oe(e){return{right:e.right,up:e.up,forward:e.forward,tanHalf:Math.tan(e.fovYDeg*Math.PI/360)}}const le=128,ue=64,ye=512;function at(){const e=u.coeffNames();var t=xt(e[0],e[1]);return u.__wbindgen_free(e[0],e[1]*4,4),t}function st(e,t,n){const r=+n;let o,i,a,s;try{o=j(e,u.__wbindgen_malloc),i=v,a=j(t,u.__wbindgen_malloc),s=v}catch(d){throw a&&u.__wbindgen_free(a,s*4,4),o&&u.__wbindgen_free(o,i*4,4),d}const c=u.errorRgba8(o,i,a,s,r);var l=Ge(c[0],c[1]).slice();return u.__wbindgen_free(c[0],c[1]*1,1),l}function ct(e,t,n,r,o){let s,c,l,d,m,g;try{s=j(e,u.__wbindgen_malloc),c=v,l=j(t,u.__wbindgen_malloc),d=v,m=M(o,u.__wbindgen_malloc),g=v}catch(b){throw m&&u.__wbindgen_free(m,g*8,8),l&&u.__wbindgen_free(l,d*4,4),s&&u.__wbindgen_free(s,c*4,4),b}const h=u.errorStats(s,c,l,d,128,64,m,g);if(h[3])throw I(h[2]);var p=S(h[0],h[1]).slice();return u.__wbindgen_free(h[0],h[1]*8,8),p}function lt(e,t,n,r){let o,i;try{let c,l,d,m,g,h,p,b;try{c=H(e,u.__wbindgen_malloc,u.__wbindgen_realloc),l=v,d=M(t,u.__wbindgen_malloc),m=v,g=H(n,u.__wbindgen_malloc,u.__wbindgen_realloc),h=v,p=Tt(r,u.__wbindgen_malloc),b=v}catch(E){throw p&&(u.__externref_drop_slice(p,b),u.__wbindgen_free(p,b*4,4)),g&&u.__wbindgen_free(g,h*1,1),d&&u.__wbindgen_free(d,m*8,8),c&&u.__wbindgen_free(c,l*1,1),E}const w=u.exportText(c,l,d,m,g,h,p,b);var a=w[0],s=w[1];if(w[3])throw a=0,s=0,I(w[2]);return o=a,i=s,$(a,s)}finally{u.__wbindgen_free(o,i,1)}}function ut(e){const t=M(e,u.__wbindgen_malloc),n=v,r=u.matrices(t,n);if(r[3])throw I(r[2]);var o=S(r[0],r[1]).slice();return u.__wbindgen_free(r[0],r[1]*8,8),o}function ft(e){const t=M(e,u.__wbindgen_malloc),n=v,r=u.minIrradiance(t,n);if(r[3])throw I(r[2]);var o=S(r[0],r[1]).slice();return u.__wbindgen_free(r[0],r[1]*8,8),o}function ve(e,t,n){const r=+t,o=+n,i=j(e,u.__wbindgen_malloc),a=v,s=u.previewRgba8(i,a,r,o);var c=Ge(s[0],s[1]).slice();return u.__wbindgen_free(s[0],s[1]*1,1),c}function dt(e,t,n){const r=+t,o=+n,i=M(e,u.__wbindgen_malloc),a=v,s=u.rotateCoeffs(i,a,r,o);if(s[3])throw I(s[2]);var c=S(s[0],s[1]).slice();return u.__wbindgen_free(s[0],s[1]*8,8),c}function ht(e,t){const n=u.rotationMatrix(e,t);var r=S(n[0],n[1]).slice();return u.__wbindgen_free(n[0],n[1]*8,8),r}function mt(e,t,n){const i=M(e,u.__wbindgen_malloc),a=v,s=u.shIrradianceMap(i,a,128,64);if(s[3])throw I(s[2]);var c=vt(s[0],s[1]).slice();return u.__wbindgen_free(s[0],s[1]*4,4),c}function gt(){let e,t;try{const n=u.version();return e=n[0],t=n[1],$(n[0],n[1])}finally{u.__wbindgen_free(e,t,1)}}function pt(e,t,n){const r=+n;let o,i,a,s;try{o=M(e,u.__wbindgen_malloc),i=v,a=H(t,u.__wbindgen_malloc,u.__wbindgen_realloc),s=v}catch(d){throw a&&u.__wbindgen_free(a,s*1,1),o&&u.__wbindgen_free(o,i*8,8),d}const c=u.windowApply(o,i,a,s,r);if(c[3])throw I(c[2]);var l=S(c[0],c[1]).slice();return u.__wbindgen_free(c[0],c[1]*8,8),l}function bt(e,t){let n,r,o,i;try{n=M(e,u.__wbindgen_malloc),r=v,o=H(t,u.__wbindgen_malloc,u.__wbindgen_realloc),i=v}catch(c){throw o&&u.__wbindgen_free(o,i*1,1),n&&u.__wbindgen_free(n,r*8,8),c}const a=u.windowAuto(n,r,o,i);if(a[3])throw I(a[2]);var s=S(a[0],a[1]).slice();return u.__wbindgen_free(a[0],a[1]*8,8),s}function wt(e,t){let n,r,o,i;try{n=M(e,u.__wbindgen_malloc),r=v,o=M(t,u.__wbindgen_malloc),i=v}catch(c){throw o&&u.__wbindgen_free(o,i*8,8),n&&u.__wbindgen_free(n,r*8,8),c}const a=u.windowChange(n,r,o,i);if(a[3])throw I(a[2]);var s=S(a[0],a[1]).slice();return u.__wbindgen_free(a[0],a[1]*8,8),s}function _t(){return{__proto__:null,"./sh9_wasm_bg.js":{__proto__:null,__wbg_Error_208446807d0d1e30:function(t,n){return Error($(t,n))},__wbg___wbindgen_string_get_7ce8eee7fd327545:function(t,n){const r=n,o=typeof r=="string"?r:void 0;var i=Et(o)?0:H(o,u.__wbindgen_malloc,u.__wbindgen_realloc),a=v;Z().setInt32((t>>>0)+4,a,!0),Z().setInt32((t>>>0)+0,i,!0)},__wbg___wbindgen_throw_4c88d8bf264fd984:function(t,n){throw new Error($(t,n))},__wbindgen_generic_0000000000000001:function(t,n){return $(t,n)},__wbindgen_init_externref_table:function(){const t=u.__wbindgen_externrefs;t.set(0,void 0),t.set(1024,void 0),t.set(1025,null),t.set(1026,!0),t.set(1027,!1)}}}}typeof FinalizationRegistry>"u"||new FinalizationRegistry(e=>u.__wbg_envmap_free(e,1));typeof FinalizationRegistry>"u"||new FinalizationRegistry(e=>u.__wbg_lights_free(e,1));function yt(e){const t=u.__externref_table_alloc();return u.__wbindgen_externrefs.set(t,e),t}function vt(e,t){return e=e>>>0,ke().subarray(e/4,e/4+t)}function S(e,t){return e=e>>>0,De().subarray(e/8,e/8+t)}function xt(e,t){e=e>>>0;const n=Z(),r=[];for(let o=e;o<e+4*t;o+=4)r.push(u.__wbindgen_externrefs.get(n.getUint32(o,!0)));return u.__externref_drop_slice(e,t),r}function Ge(e,t){return e=e>>>0,z().subarray(e/1,e/1+t)}let N=null;function Z(){return(N===null||N.buffer.detached===!0||N.buffer.detached===void 0&&N.buffer!==u.memory.buffer)&&(N=new DataView(u.memory.buffer)),N}let G=null;function ke(){return(G===null||G.byteLength===0)&&(G=new Float32Array(u.memory.buffer)),G}let k=null;function De(){return(k===null||k.byteLength===0)&&(k=new Float64Array(u.memory.buffer)),k}function $(e,t){return e=e>>>0,Rt(z().subarray(e,e+t))}let D=null;function z(){return(D===null||D.byteLength===0)&&(D=new Uint8Array(u.memory.buffer)),D}function Et(e){return e==null}function j(e,t){const n=t(e.length*4,4)>>>0;return ke().set(e,n/4),v=e.length,n}function M(e,t){const n=t(e.length*8,8)>>>0;return De().set(e,n/8),v=e.length,n}function Tt(e,t){const n=t(e.length*4,4)>>>0;for(let r=0;r<e.length;r++){const o=yt(e[r]);Z().setUint32(n+4*r,o,!0)}return v=e.length,n}function H(e,t,n){if(n===void 0){const s=W.encode(e),c=t(s.length,1)>>>0;return z().subarray(c,c+s.length).set(s),v=s.length,c}let r=e.length,o=t(r,1)>>>0;const i=z();let a=0;for(;a<r;a++){const s=e.charCodeAt(a);if(s>127)break;i[o+a]=s}if(a!==r){a!==0&&(e=e.slice(a)),o=n(o,r,r=a+e.length*3,1)>>>0;const s=z().subarray(o+a,o+r),c=W.encodeInto(e,s);a+=c.written,o=n(o,r,a,1)>>>0}return v=a,o}function I(e){const t=u.__wbindgen_externrefs.get(e);return u.__externref_table_dealloc(e),t}let K=new TextDecoder("utf-8",{ignoreBOM:!0});K.decode();const At=2146435072;let ae=0;function Rt(e){return ae+=e.length,ae>=At&&(K=new TextDecoder("utf-8",{ignoreBOM:!0}),K.decode(),ae=e.length),K.decode(e)}const W=new TextEncoder;"encodeInto"in W||(W.encodeInto=function(e,t){const n=W.encode(e);return t.set(n),{read:e.length,written:n.length}});let v=0,u;function Mt(e,t){return u=e.exports,N=null,G=null,k=null,D=null,u.__wbindgen_start(),u}async function Pt(e,t){if(typeof Response=="function"&&e instanceof Response){if(!e.ok)throw new Error(`failed to fetch Wasm: ${e.status} ${e.statusText} fetching '${e.url}'`);if(typeof WebAssembly.instantiateStreaming=="function")try{return await WebAssembly.instantiateStreaming(e,t)}catch(o){if(n(e.type)&&e.headers.get("Content-Type")!=="application/wasm")console.warn("`WebAssembly.instantiateStreaming` failed because your server does not serve Wasm with `application/wasm` MIME type. Falling back to `WebAssembly.instantiate` which is slower. Original error:\n",o);else throw o}const r=await e.arrayBuffer();return await WebAssembly.instantiate(r,t)}else{const r=await WebAssembly.instantiate(e,t);return r instanceof WebAssembly.Instance?{instance:r,module:e}:r}function n(r){switch(r){case"basic":case"cors":case"default":return!0}return!1}}let O;async function Ut(e){return u!==void 0?u:(O===void 0&&(O=It(e),O.catch(()=>{O=void 0})),O)}async function It(e){e!==void 0&&(Object.getPrototypeOf(e)===Object.prototype?{module_or_path:e}=e:console.warn("using deprecated parameters for the initialization function; pass a single object instead")),e===void 0&&(e=new URL(""+new URL("sh9_wasm_bg-o5IA4fsq.wasm",import.meta.url).href,import.meta.url));const t=_t();(typeof e=="string"||typeof Request=="function"&&e instanceof Request||typeof URL=="function"&&e instanceof URL)&&(e=fetch(e));const{instance:n,module:r}=await Pt(await e,t);return Mt(n)}let xe=null;function St(){return xe??=Ut(),xe}class Nt{renderer;orbit=Ce();original=new Float64Array(27);coeffs=new Float64Array(27);info=null;yaw=0;pitch=0;exposureStops=0;tonemap="aces";showBackground=!0;object="sphere";meshes={sphere:rt(),torus:ot(),mesh:null};exact=null;exactFor={yaw:0,pitch:0};effective=new Float64Array(27);shMap=new Float32Array(3*le*ue);stats={mean:0,max:0,min:[0,0,0]};frameQueued=!1;get exposure(){return Math.pow(2,this.exposureStops)}setRenderer(t){this.renderer=t,t.setMesh(this.meshes[this.object])}setObject(t){const n=this.meshes[t];n&&(this.object=t,this.renderer.setMesh(n),this.requestFrame())}lightingChanged(){if(this.effective=Float64Array.from(dt(this.coeffs,this.yaw,this.pitch)),this.shMap=mt(this.effective),this.exact){const t=ct(this.shMap,this.exact,le,ue,this.effective);this.stats={mean:t[0],max:t[1],min:[t[2],t[3],t[4]]}}this.requestFrame()}requestFrame(){this.frameQueued||(this.frameQueued=!0,requestAnimationFrame(()=>{this.frameQueued=!1,this.draw()}))}canvas(){return document.getElementById("view")}frame(){const t=this.canvas(),n=Math.min(window.devicePixelRatio||1,2),r=Math.max(1,Math.round(t.clientWidth*n)),o=Math.max(1,Math.round(t.clientHeight*n)),i=this.meshes[this.object],a=et(this.orbit,i.center,i.radius,r,o);return{width:r,height:o,camera:a,viewProj:Qe(nt(a),tt(a)),model:Ie(),irradiance:ut(this.effective),exposure:this.exposure,tonemap:it[this.tonemap],envRotation:Ze(ht(this.yaw,this.pitch)),showBackground:this.showBackground,clear:[.16,.17,.19]}}draw(){this.renderer.render(this.frame()),document.body.dataset.frames=String(Number(document.body.dataset.frames??0)+1)}}const $e=`#version 300 es
precision highp float;
precision highp int;
const float PI = 3.14159265358979;
const int TONEMAP_NONE = 3;
const int TONEMAP_REINHARD = 1;
const int TONEMAP_ACES = 2;
const int FLAG_MIRRORED = 1;
const int FLAG_SRGB_IN_SHADER = 2;
uniform float u_exposure;
uniform int u_tonemap;
uniform int u_flags;

vec3 tonemap(vec3 c, int mode) {
  if (mode == TONEMAP_NONE) { return c; }
  vec3 x = clamp(c, vec3(0.0), vec3(1e18));
  vec3 y;
  if (mode == TONEMAP_REINHARD) {
    y = x / (vec3(1.0) + x);
  } else if (mode == TONEMAP_ACES) {
    y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
  } else {
    y = x;
  }
  return clamp(y, vec3(0.0), vec3(1.0));
}

vec3 srgb_encode(vec3 c) {
  vec3 l = clamp(c, vec3(0.0), vec3(1.0));
  vec3 hi = 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055;
  vec3 lo = 12.92 * l;
  return mix(hi, lo, lessThanEqual(l, vec3(0.0031308)));
}

vec3 finish(vec3 radiance) {
  vec3 c = tonemap(radiance * u_exposure, u_tonemap);
  if ((u_flags & FLAG_SRGB_IN_SHADER) != 0) { c = srgb_encode(c); }
  return c;
}
`,Ct=`#version 300 es
precision highp float;
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec3 a_normal;
layout(location = 2) in vec2 a_uv;
uniform mat4 u_view_proj;
uniform mat4 u_model;
uniform mat4 u_normal_matrix;
out vec3 v_normal;
out vec2 v_uv;
void main() {
  vec4 world = u_model * vec4(a_position, 1.0);
  vec4 clip = u_view_proj * world;
  // The projection has WebGPU's depth range [0, 1]; GL clips z to [-w, w].
  gl_Position = vec4(clip.xy, 2.0 * clip.z - clip.w, clip.w);
  v_normal = (u_normal_matrix * vec4(a_normal, 0.0)).xyz;
  v_uv = a_uv;
}
`,Bt=`${$e}
in vec3 v_normal;
in vec2 v_uv;
uniform mat4 u_irr[3];
uniform vec4 u_base_color;
uniform sampler2D u_base_color_tex;
out vec4 o_color;

// E(n) = n^T M n with n = (x, y, z, 1) (RH2001 eq. 11).
vec3 irradiance(vec3 n) {
  vec4 v = vec4(n, 1.0);
  return vec3(dot(v, u_irr[0] * v), dot(v, u_irr[1] * v), dot(v, u_irr[2] * v));
}

void main() {
  vec3 a = texture(u_base_color_tex, v_uv).rgb * u_base_color.rgb;
  vec3 n = normalize(v_normal);
  bool mirrored = (u_flags & FLAG_MIRRORED) != 0;
  if (gl_FrontFacing == mirrored) { n = -n; }
  vec3 e = max(irradiance(n), vec3(0.0));
  o_color = vec4(finish(a * e / PI), 1.0);
}
`,Ft=`#version 300 es
void main() {
  // One triangle covering the viewport, at the far plane.
  int i = gl_VertexID;
  float x = float((i << 1) & 2) * 2.0 - 1.0;
  float y = float(i & 2) * 2.0 - 1.0;
  gl_Position = vec4(x, y, 1.0, 1.0);
}
`,Lt=`${$e}
uniform vec3 u_right;
uniform vec3 u_up;
uniform vec3 u_forward;
uniform mat3 u_rt;      // R^T (column-major upload of the row-major matrix)
uniform vec4 u_view;    // width, height, tan(fov_y / 2), aspect
uniform sampler2D u_env;
out vec4 o_color;

vec3 texel(int x, int y, ivec2 size) {
  int xw = ((x % size.x) + size.x) % size.x;
  int yc = clamp(y, 0, size.y - 1);
  return texelFetch(u_env, ivec2(xw, yc), 0).rgb;
}

void main() {
  // gl_FragCoord has its origin at the bottom-left: nx, ny as in
  // background.wgsl with the row counted from the top.
  float nx = 2.0 * gl_FragCoord.x / u_view.x - 1.0;
  float ny = 2.0 * gl_FragCoord.y / u_view.y - 1.0;
  float t = u_view.z;
  vec3 d = normalize(u_forward + u_right * (nx * t * u_view.w) + u_up * (ny * t));
  vec3 l = normalize(u_rt * d);
  ivec2 size = textureSize(u_env, 0);
  float u = atan(l.x, l.z) / (2.0 * PI) + 0.5;
  float v = acos(clamp(l.y, -1.0, 1.0)) / PI;
  float fx = u * float(size.x) - 0.5;
  float fy = v * float(size.y) - 0.5;
  int ix = int(floor(fx));
  int iy = int(floor(fy));
  float tx = fx - floor(fx);
  float ty = fy - floor(fy);
  vec3 top = mix(texel(ix, iy, size), texel(ix + 1, iy, size), tx);
  vec3 bot = mix(texel(ix, iy + 1, size), texel(ix + 1, iy + 1, size), tx);
  o_color = vec4(finish(mix(top, bot, ty)), 1.0);
}
`;function Ee(e,t,n,r){const o=e.createProgram();for(const[i,a]of[[e.VERTEX_SHADER,t],[e.FRAGMENT_SHADER,n]]){const s=e.createShader(i);if(e.shaderSource(s,a),e.compileShader(s),!e.getShaderParameter(s,e.COMPILE_STATUS))throw new Error(`WebGL2 ${r} shader: ${e.getShaderInfoLog(s)}`);e.attachShader(o,s)}if(e.linkProgram(o),!e.getProgramParameter(o,e.LINK_STATUS))throw new Error(`WebGL2 ${r} program: ${e.getProgramInfoLog(o)}`);return o}class Te{constructor(t){this.canvas=t;const n=t.getContext("webgl2",{antialias:!1,preserveDrawingBuffer:!0,alpha:!1});if(!n)throw new Error("this browser has neither WebGPU nor WebGL2");this.gl=n;const r=n.getExtension("WEBGL_debug_renderer_info");this.description=String(r?n.getParameter(r.UNMASKED_RENDERER_WEBGL):n.getParameter(n.RENDERER)),this.surface=Ee(n,Ct,Bt,"surface"),this.background=Ee(n,Ft,Lt,"background"),this.env=n.createTexture(),this.white=this.rgba8(new Uint8Array([255,255,255,255]),1,1),this.emptyVao=n.createVertexArray(),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}canvas;kind="webgl2";description="";gl;surface;background;env;white;parts=[];emptyVao;loc=new Map;u(t,n){const r=`${t===this.surface?"s":"b"}:${n}`;return this.loc.has(r)||this.loc.set(r,this.gl.getUniformLocation(t,n)),this.loc.get(r)}rgba8(t,n,r){const o=this.gl,i=o.createTexture();return o.bindTexture(o.TEXTURE_2D,i),o.pixelStorei(o.UNPACK_COLORSPACE_CONVERSION_WEBGL,o.NONE),t instanceof Uint8Array?o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,n,r,0,o.RGBA,o.UNSIGNED_BYTE,t):o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,o.RGBA,o.UNSIGNED_BYTE,t),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MIN_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MAG_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_S,o.REPEAT),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_T,o.REPEAT),i}setEnvironment(t,n,r){const o=this.gl;o.bindTexture(o.TEXTURE_2D,this.env),o.pixelStorei(o.UNPACK_ALIGNMENT,4),o.texImage2D(o.TEXTURE_2D,0,o.RGBA32F,n,r,0,o.RGBA,o.FLOAT,t),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MIN_FILTER,o.NEAREST),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MAG_FILTER,o.NEAREST)}setMesh(t){const n=this.gl;for(const r of this.parts)n.deleteVertexArray(r.vao),r.buffers.forEach(o=>n.deleteBuffer(o)),r.tex!==this.white&&n.deleteTexture(r.tex);this.parts=t.parts.map(r=>{const o=n.createVertexArray();n.bindVertexArray(o);const i=[];[[r.positions,3],[r.normals,3],[r.uvs,2]].forEach(([c,l],d)=>{const m=n.createBuffer();n.bindBuffer(n.ARRAY_BUFFER,m),n.bufferData(n.ARRAY_BUFFER,c,n.STATIC_DRAW),n.enableVertexAttribArray(d),n.vertexAttribPointer(d,l,n.FLOAT,!1,0,0),i.push(m)});const a=n.createBuffer();n.bindBuffer(n.ELEMENT_ARRAY_BUFFER,a),n.bufferData(n.ELEMENT_ARRAY_BUFFER,r.indices,n.STATIC_DRAW),i.push(a),n.bindVertexArray(null);const s=r.texture?this.rgba8(r.texture,r.texture.width,r.texture.height):this.white;return{vao:o,buffers:i,count:r.indices.length,tex:s,baseColor:r.baseColor}})}common(t,n,r){const o=this.gl;o.uniform1f(this.u(t,"u_exposure"),n.exposure),o.uniform1i(this.u(t,"u_tonemap"),n.tonemap),o.uniform1i(this.u(t,"u_flags"),r)}render(t){const n=this.gl,{width:r,height:o}=t;(this.canvas.width!==r||this.canvas.height!==o)&&(this.canvas.width=r,this.canvas.height=o),n.viewport(0,0,r,o);const i=t.clear.map(s=>Math.min(Math.max(s,0),1));if(n.clearColor(i[0],i[1],i[2],1),n.clearDepth(1),n.clear(n.COLOR_BUFFER_BIT|n.DEPTH_BUFFER_BIT),n.disable(n.CULL_FACE),t.showBackground){n.disable(n.DEPTH_TEST),n.useProgram(this.background),this.common(this.background,t,Q);const s=Oe(t.camera);n.uniform3fv(this.u(this.background,"u_right"),s.right),n.uniform3fv(this.u(this.background,"u_up"),s.up),n.uniform3fv(this.u(this.background,"u_forward"),s.forward);const c=Se(t.envRotation);n.uniformMatrix3fv(this.u(this.background,"u_rt"),!1,[0,1,2].flatMap(l=>[c[0][l],c[1][l],c[2][l]])),n.uniform4f(this.u(this.background,"u_view"),r,o,s.tanHalf,t.camera.aspect),n.activeTexture(n.TEXTURE0),n.bindTexture(n.TEXTURE_2D,this.env),n.uniform1i(this.u(this.background,"u_env"),0),n.bindVertexArray(this.emptyVao),n.drawArrays(n.TRIANGLES,0,3)}n.enable(n.DEPTH_TEST),n.depthFunc(n.LESS),n.useProgram(this.surface);const a=t.model[0][0]*(t.model[1][1]*t.model[2][2]-t.model[1][2]*t.model[2][1])-t.model[0][1]*(t.model[1][0]*t.model[2][2]-t.model[1][2]*t.model[2][0])+t.model[0][2]*(t.model[1][0]*t.model[2][1]-t.model[1][1]*t.model[2][0]);this.common(this.surface,t,Q|(a<0?Le:0)),n.uniformMatrix4fv(this.u(this.surface,"u_view_proj"),!1,B(t.viewProj)),n.uniformMatrix4fv(this.u(this.surface,"u_model"),!1,B(t.model)),n.uniformMatrix4fv(this.u(this.surface,"u_normal_matrix"),!1,B(Ne(t.model))),n.uniformMatrix4fv(this.u(this.surface,"u_irr"),!1,Float32Array.from(t.irradiance)),n.uniform1i(this.u(this.surface,"u_base_color_tex"),0);for(const s of this.parts)n.uniform4fv(this.u(this.surface,"u_base_color"),s.baseColor),n.activeTexture(n.TEXTURE0),n.bindTexture(n.TEXTURE_2D,s.tex),n.bindVertexArray(s.vao),n.drawElements(n.TRIANGLES,s.count,n.UNSIGNED_INT,0);n.bindVertexArray(null)}async idle(){}async capture(t){this.render(t);const n=this.gl,{width:r,height:o}=t,i=new Uint8Array(4*r*o);n.readPixels(0,0,r,o,n.RGBA,n.UNSIGNED_BYTE,i);const a=new Uint8Array(i.length);for(let s=0;s<o;s++)a.set(i.subarray(4*r*(o-1-s),4*r*(o-s)),4*r*s);return{width:r,height:o,data:a}}}const Ot=`// sh9.wgsl — irradiance environment maps as a quadratic form, per pixel.
//
// Ramamoorthi & Hanrahan, "An Efficient Representation for Irradiance
// Environment Maps", SIGGRAPH 2001 (RH2001), eq. 11-12: with nine lighting
// coefficients L_lm per colour channel, the irradiance at unit normal n is
//
//     E(n) = (x, y, z, 1) M (x, y, z, 1)^T
//
// for one symmetric 4x4 matrix M per channel. This file evaluates that form
// for every pixel: no irradiance texture, one texture pass (the albedo).
//
// The file is self-contained WGSL: the native renderer (crates/sh9-render,
// wgpu) and the browser viewer (WebGPU) load it unchanged. Nothing is
// templated in from the host.
//
// Frame: every direction is in sh9's canonical frame, the RH2001 / Debevec
// light-probe frame (x right, y up, +z the centre of the angular probe),
// which is also the world frame of the renderer.
//
// ---------------------------------------------------------------------------
// Bindings
//
// group(0) binding(0)  Uniforms                      (vertex, fragment, compute)
// group(0) binding(1)  base_color_tex: texture_2d<f32> — create it as an
//                      sRGB format (rgba8unorm-srgb) so sampling returns
//                      linear values; bind a 1x1 white texture when the
//                      material has none.
// group(0) binding(2)  base_color_samp: sampler (filtering)
// group(0) binding(3)  background_tex: texture_2d<f32> — linear radiance of
//                      the environment seen through each pixel, one texel
//                      per pixel of the target (rgba32float, read with
//                      textureLoad, no sampler). Used by fs_background only.
// group(1) binding(0)  normals_in:  array<vec4<f32>> (storage, read)       } cs_irradiance
// group(1) binding(1)  irradiance_out: array<vec4<f32>> (storage, rw)     } only
//
// Entry points
//
// vs_main / fs_main      lit surface: albedo * E(n) / pi
// vs_main / fs_albedo    the same surface with albedo only (benchmark baseline)
// vs_background / fs_background   full-screen environment background
// cs_irradiance          E(n) for a buffer of normals (tests)
//
// Output encoding: fs_main, fs_albedo and fs_background return linear,
// tone-mapped colour and rely on an sRGB render target (rgba8unorm-srgb) to
// encode it; a host whose target is not sRGB (e.g. a bgra8unorm canvas) sets
// FLAG_SRGB_IN_SHADER and the shader encodes instead. With TONEMAP_NONE and a
// float target (rgba16float) the output is linear radiance times exposure.
// ---------------------------------------------------------------------------

// Uniforms. std140-compatible layout, 416 bytes:
//
//   offset  field
//        0  view_proj      clip-from-world (WebGPU clip space, depth 0..1)
//       64  model          world-from-model
//      128  normal_matrix  inverse transpose of model's upper 3x3, in the
//                          upper 3x3 of a mat4x4 (rest unused)
//      192  irr_r          RH2001 eq. 12 matrix M of the red channel
//      256  irr_g          ... green
//      320  irr_b          ... blue
//      384  base_color     linear RGBA factor, multiplies the texture
//      400  exposure       linear multiplier applied before tone mapping
//      404  tonemap        TONEMAP_* below
//      408  flags          FLAG_* below
//      412  (padding)
//
// Matrices are WGSL mat4x4<f32>, which are COLUMN-major: the host writes
// column 0 (16 bytes), then column 1, ... For view_proj, model and
// normal_matrix that means transposing a row-major host matrix. The
// irradiance matrices are symmetric (M = M^T), so row- or column-major
// upload gives the same matrix; sh9-render still writes columns.
struct Uniforms {
    view_proj: mat4x4<f32>,
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    irr_r: mat4x4<f32>,
    irr_g: mat4x4<f32>,
    irr_b: mat4x4<f32>,
    base_color: vec4<f32>,
    exposure: f32,
    tonemap: u32,
    flags: u32,
    _pad: u32,
};

// Tone-mapping operators (per channel, after exposure; negatives -> 0).
const TONEMAP_LINEAR: u32 = 0u;   // clamp to [0, 1]
const TONEMAP_REINHARD: u32 = 1u; // x / (1 + x)
const TONEMAP_ACES: u32 = 2u;     // Narkowicz's ACES fit, clamped
const TONEMAP_NONE: u32 = 3u;     // unchanged (float targets)

// Flags.
// The model matrix has a negative determinant (a mirroring transform), so
// front faces appear with clockwise winding.
const FLAG_MIRRORED: u32 = 1u;
// Encode sRGB in the shader (for targets that are not sRGB formats).
const FLAG_SRGB_IN_SHADER: u32 = 2u;

const PI: f32 = 3.14159265358979;

@group(0) @binding(0) var<uniform> u: Uniforms;
@group(0) @binding(1) var base_color_tex: texture_2d<f32>;
@group(0) @binding(2) var base_color_samp: sampler;
@group(0) @binding(3) var background_tex: texture_2d<f32>;

@group(1) @binding(0) var<storage, read> normals_in: array<vec4<f32>>;
@group(1) @binding(1) var<storage, read_write> irradiance_out: array<vec4<f32>>;

// ---------------------------------------------------------------------------
// Irradiance

// E(n) = n^T M n with n = (x, y, z, 1), one matrix per channel (RH2001 eq. 11).
// \`n\` must be unit length. The result can be slightly negative where the
// nine-term approximation rings (strong, small lights); callers clamp.
fn sh9_irradiance(m_r: mat4x4<f32>, m_g: mat4x4<f32>, m_b: mat4x4<f32>, n: vec3<f32>) -> vec3<f32> {
    let v = vec4<f32>(n, 1.0);
    return vec3<f32>(dot(v, m_r * v), dot(v, m_g * v), dot(v, m_b * v));
}

// The irradiance of the bound lighting.
fn irradiance(n: vec3<f32>) -> vec3<f32> {
    return sh9_irradiance(u.irr_r, u.irr_g, u.irr_b, n);
}

// ---------------------------------------------------------------------------
// Tone mapping and encoding

fn tonemap(c: vec3<f32>, mode: u32) -> vec3<f32> {
    if (mode == TONEMAP_NONE) {
        return c;
    }
    // Negatives -> 0; bounded so the ACES fit stays finite.
    let x = clamp(c, vec3<f32>(0.0), vec3<f32>(1e18));
    var y: vec3<f32>;
    if (mode == TONEMAP_REINHARD) {
        y = x / (vec3<f32>(1.0) + x);
    } else if (mode == TONEMAP_ACES) {
        y = (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14);
    } else {
        y = x;
    }
    return clamp(y, vec3<f32>(0.0), vec3<f32>(1.0));
}

fn srgb_encode(c: vec3<f32>) -> vec3<f32> {
    let l = clamp(c, vec3<f32>(0.0), vec3<f32>(1.0));
    let hi = 1.055 * pow(l, vec3<f32>(1.0 / 2.4)) - 0.055;
    let lo = 12.92 * l;
    return select(hi, lo, l <= vec3<f32>(0.0031308));
}

// Exposure, tone map, optional sRGB encoding.
fn finish(radiance: vec3<f32>) -> vec3<f32> {
    var c = tonemap(radiance * u.exposure, u.tonemap);
    if ((u.flags & FLAG_SRGB_IN_SHADER) != 0u) {
        c = srgb_encode(c);
    }
    return c;
}

// ---------------------------------------------------------------------------
// Lit surface

struct VsIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) uv: vec2<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var out: VsOut;
    let world = u.model * vec4<f32>(v.position, 1.0);
    out.clip = u.view_proj * world;
    out.normal = (u.normal_matrix * vec4<f32>(v.normal, 0.0)).xyz;
    out.uv = v.uv;
    return out;
}

// Linear albedo: the sRGB-decoded texture times the base colour factor.
fn albedo(uv: vec2<f32>) -> vec3<f32> {
    return textureSample(base_color_tex, base_color_samp, uv).rgb * u.base_color.rgb;
}

// The shading normal, facing the side of the surface that is seen (the
// renderer draws both sides of every triangle).
fn shading_normal(n_interp: vec3<f32>, front_facing: bool) -> vec3<f32> {
    var n = normalize(n_interp);
    let mirrored = (u.flags & FLAG_MIRRORED) != 0u;
    if (front_facing == mirrored) {
        n = -n;
    }
    return n;
}

// Lambertian surface: outgoing radiance = albedo * E(n) / pi.
@fragment
fn fs_main(in: VsOut, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    let a = albedo(in.uv);
    let n = shading_normal(in.normal, front_facing);
    let e = max(irradiance(n), vec3<f32>(0.0));
    return vec4<f32>(finish(a * e / PI), 1.0);
}

// Albedo only (as if E = pi everywhere): the same texture pass without the
// quadratic form, to measure what the lighting costs.
@fragment
fn fs_albedo(in: VsOut, @builtin(front_facing) front_facing: bool) -> @location(0) vec4<f32> {
    let a = albedo(in.uv);
    return vec4<f32>(finish(a), 1.0);
}

// ---------------------------------------------------------------------------
// Background: one texel of background_tex per pixel.

@vertex
fn vs_background(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    // One triangle covering the viewport, at the far plane.
    let x = f32((i << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(i & 2u) * 2.0 - 1.0;
    return vec4<f32>(x, y, 1.0, 1.0);
}

@fragment
fn fs_background(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {
    let texel = vec2<i32>(floor(p.xy));
    let radiance = textureLoad(background_tex, texel, 0).rgb;
    return vec4<f32>(finish(radiance), 1.0);
}

// ---------------------------------------------------------------------------
// E(n) at a buffer of normals: irradiance_out[i] = (E(normalize(n_i)), 1).

@compute @workgroup_size(64)
fn cs_irradiance(@builtin(global_invocation_id) id: vec3<u32>) {
    let i = id.x;
    if (i >= arrayLength(&normals_in)) {
        return;
    }
    let n = normalize(normals_in[i].xyz);
    irradiance_out[i] = vec4<f32>(irradiance(n), 1.0);
}
`,Gt=`// background.wgsl — the environment seen through every pixel, for
// sh9.wgsl's fs_background, which reads one texel per pixel of
// \`background_tex\` (linear radiance) and applies exposure and tone mapping.
//
// This is the browser's stand-in for sh9-render's CPU lookup
// (crates/sh9-render/src/background.rs): the same camera rays (pixel
// centres, \`d = forward + nx tan aspect right + ny tan up\`), the same
// rotation (\`R^T d\`), and the latlong mapping of crates/sh9/src/layout/
// latlong.rs (\`phi = atan2(d.x, d.z)\`, \`u = phi / 2pi + 1/2\`,
// \`theta = acos(d.y)\`, \`v = theta / pi\`, texel centres at half-integers,
// bilinear, x wraps). Any layout reaches the GPU as a latlong resampled by
// the same core mapping (sh9-wasm EnvMap::display_latlong).

struct Params {
    right: vec4<f32>,
    up: vec4<f32>,
    forward: vec4<f32>,
    // Rows of R^T (the inverse environment rotation).
    rt0: vec4<f32>,
    rt1: vec4<f32>,
    rt2: vec4<f32>,
    // width, height (pixels), tan(fov_y / 2), aspect
    view: vec4<f32>,
};

@group(0) @binding(0) var<uniform> p: Params;
@group(0) @binding(1) var env: texture_2d<f32>;
@group(0) @binding(2) var out_tex: texture_storage_2d<rgba32float, write>;

const PI: f32 = 3.14159265358979;

fn texel(x: i32, y: i32, size: vec2<i32>) -> vec3<f32> {
    let xw = ((x % size.x) + size.x) % size.x;
    let yc = clamp(y, 0, size.y - 1);
    return textureLoad(env, vec2<i32>(xw, yc), 0).rgb;
}

@compute @workgroup_size(8, 8)
fn cs_background(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = u32(p.view.x);
    let h = u32(p.view.y);
    if (id.x >= w || id.y >= h) {
        return;
    }
    let nx = 2.0 * (f32(id.x) + 0.5) / p.view.x - 1.0;
    let ny = 1.0 - 2.0 * (f32(id.y) + 0.5) / p.view.y;
    let t = p.view.z;
    let d = normalize(p.forward.xyz + p.right.xyz * (nx * t * p.view.w) + p.up.xyz * (ny * t));
    let l = normalize(vec3<f32>(dot(p.rt0.xyz, d), dot(p.rt1.xyz, d), dot(p.rt2.xyz, d)));
    let size = vec2<i32>(textureDimensions(env));
    let u = atan2(l.x, l.z) / (2.0 * PI) + 0.5;
    let v = acos(clamp(l.y, -1.0, 1.0)) / PI;
    let fx = u * f32(size.x) - 0.5;
    let fy = v * f32(size.y) - 0.5;
    let ix = i32(floor(fx));
    let iy = i32(floor(fy));
    let tx = fx - floor(fx);
    let ty = fy - floor(fy);
    let top = mix(texel(ix, iy, size), texel(ix + 1, iy, size), tx);
    let bot = mix(texel(ix, iy + 1, size), texel(ix + 1, iy + 1, size), tx);
    textureStore(out_tex, vec2<i32>(i32(id.x), i32(id.y)), vec4<f32>(mix(top, bot, ty), 1.0));
}
`,fe=416;function Ae(e,t,n){const r=new ArrayBuffer(fe),o=new Float32Array(r),i=new Uint32Array(r);o.set(B(e.viewProj),0),o.set(B(e.model),16),o.set(B(Ne(e.model)),32);for(let a=0;a<3;a++)for(let s=0;s<16;s++)o[48+16*a+s]=e.irradiance[16*a+s];return o.set(t.slice(0,4),96),o[100]=e.exposure,i[101]=e.tonemap,i[102]=n,i[103]=0,r}function kt(e){return e[0][0]*(e[1][1]*e[2][2]-e[1][2]*e[2][1])-e[0][1]*(e[1][0]*e[2][2]-e[1][2]*e[2][0])+e[0][2]*(e[1][0]*e[2][1]-e[1][1]*e[2][0])}class pe{constructor(t){this.canvas=t}canvas;kind="webgpu";description="";onLost;device;context=null;ctx2d=null;busy=!1;pending=null;format;surface;bgDraw;bgCompute;sampler;white;env=null;parts=[];bgUniforms;bgParams;bgTex=null;bgBinds=null;depth=null;static async create(t,n=!1){if(!("gpu"in navigator)||!navigator.gpu)throw new Error("this browser has no WebGPU (navigator.gpu is missing)");const r=await navigator.gpu.requestAdapter();if(!r)throw new Error("WebGPU is present but no adapter is available");const o=new pe(t);o.device=await r.requestDevice();const i=r.info;return o.description=[i?.vendor,i?.architecture,i?.description].filter(Boolean).join(" ")||"WebGPU adapter",o.device.lost.then(a=>o.onLost?.(`WebGPU device lost: ${a.message||a.reason}`)),o.device.addEventListener("uncapturederror",a=>o.onLost?.(`WebGPU error: ${a.error.message}`)),await o.init(n),o}async idle(){for(;this.busy;)await new Promise(t=>setTimeout(t,5))}async init(t){const n=this.device;if(t){if(this.format="rgba8unorm",this.ctx2d=this.canvas.getContext("2d"),!this.ctx2d)throw new Error("could not get a 2D canvas context for WebGPU readback");this.description+=" (readback display)"}else{const s=this.canvas.getContext("webgpu");if(!s)throw new Error("could not get a WebGPU canvas context");this.context=s,this.format=navigator.gpu.getPreferredCanvasFormat(),s.configure({device:n,format:this.format,alphaMode:"opaque"})}n.pushErrorScope("validation");const r=n.createShaderModule({code:Ot,label:"sh9.wgsl"}),o=n.createShaderModule({code:Gt,label:"background.wgsl"}),i=(s,c)=>({arrayStride:4*c,attributes:[{shaderLocation:s,offset:0,format:c===3?"float32x3":"float32x2"}]});this.surface=n.createRenderPipeline({label:"surface",layout:"auto",vertex:{module:r,entryPoint:"vs_main",buffers:[i(0,3),i(1,3),i(2,2)]},fragment:{module:r,entryPoint:"fs_main",targets:[{format:this.format}]},primitive:{topology:"triangle-list",cullMode:"none",frontFace:"ccw"},depthStencil:{format:"depth24plus",depthWriteEnabled:!0,depthCompare:"less"}}),this.bgDraw=n.createRenderPipeline({label:"background",layout:"auto",vertex:{module:r,entryPoint:"vs_background"},fragment:{module:r,entryPoint:"fs_background",targets:[{format:this.format}]},primitive:{topology:"triangle-list"},depthStencil:{format:"depth24plus",depthWriteEnabled:!1,depthCompare:"always"}}),this.bgCompute=n.createComputePipeline({label:"background lookup",layout:"auto",compute:{module:o,entryPoint:"cs_background"}});const a=await n.popErrorScope();if(a)throw new Error(`WebGPU pipeline creation failed: ${a.message}`);this.sampler=n.createSampler({magFilter:"linear",minFilter:"linear",addressModeU:"repeat",addressModeV:"repeat"}),this.white=this.rgba8Texture(new Uint8Array([255,255,255,255]),1,1),this.bgUniforms=n.createBuffer({size:fe,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.bgParams=n.createBuffer({size:112,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}rgba8Texture(t,n,r){const o=this.device.createTexture({size:[n,r],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST});return this.device.queue.writeTexture({texture:o},t,{bytesPerRow:4*n},[n,r]),o}setEnvironment(t,n,r){this.env?.destroy(),this.env=this.device.createTexture({size:[n,r],format:"rgba32float",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST}),this.device.queue.writeTexture({texture:this.env},t,{bytesPerRow:16*n},[n,r]),this.bgBinds=null}setMesh(t){for(const o of this.parts)[o.pos,o.nrm,o.uv,o.idx,o.uniforms].forEach(i=>i.destroy());const n=this.device,r=(o,i)=>{const a=n.createBuffer({size:Math.max(4,Math.ceil(o.byteLength/4)*4),usage:i|GPUBufferUsage.COPY_DST});return n.queue.writeBuffer(a,0,o),a};this.parts=t.parts.map(o=>{const i=n.createBuffer({size:fe,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST});let a=this.white;o.texture&&(a=n.createTexture({size:[o.texture.width,o.texture.height],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST|GPUTextureUsage.RENDER_ATTACHMENT}),n.queue.copyExternalImageToTexture({source:o.texture},{texture:a},[o.texture.width,o.texture.height]));const s=n.createBindGroup({layout:this.surface.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:i}},{binding:1,resource:a.createView()},{binding:2,resource:this.sampler}]});return{pos:r(o.positions,GPUBufferUsage.VERTEX),nrm:r(o.normals,GPUBufferUsage.VERTEX),uv:r(o.uvs,GPUBufferUsage.VERTEX),idx:r(o.indices,GPUBufferUsage.INDEX),count:o.indices.length,uniforms:i,bind:s,baseColor:o.baseColor}})}ensureTargets(t,n){if(this.depth&&this.depth.width===t&&this.depth.height===n&&this.bgBinds)return;const r=this.device;(!this.depth||this.depth.width!==t||this.depth.height!==n)&&(this.depth?.destroy(),this.bgTex?.destroy(),this.depth=r.createTexture({size:[t,n],format:"depth24plus",usage:GPUTextureUsage.RENDER_ATTACHMENT}),this.bgTex=r.createTexture({size:[t,n],format:"rgba32float",usage:GPUTextureUsage.STORAGE_BINDING|GPUTextureUsage.TEXTURE_BINDING})),this.bgBinds={draw:r.createBindGroup({layout:this.bgDraw.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgUniforms}},{binding:3,resource:this.bgTex.createView()}]}),compute:r.createBindGroup({layout:this.bgCompute.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgParams}},{binding:1,resource:this.env.createView()},{binding:2,resource:this.bgTex.createView()}]})}}render(t){if(this.context){this.draw(t,this.context.getCurrentTexture().createView());return}this.pending=t,!this.busy&&(this.busy=!0,(async()=>{for(;this.pending;){const n=this.pending;this.pending=null;try{const r=await this.capture(n);this.ctx2d.putImageData(new ImageData(new Uint8ClampedArray(r.data),r.width,r.height),0,0)}catch(r){this.onLost?.(`WebGPU readback failed: ${r instanceof Error?r.message:r}`)}}this.busy=!1})())}async capture(t){const n=this.device,{width:r,height:o}=t,i=n.createTexture({size:[r,o],format:this.format,usage:GPUTextureUsage.RENDER_ATTACHMENT|GPUTextureUsage.COPY_SRC});this.draw(t,i.createView());const a=Math.ceil(4*r/256)*256,s=n.createBuffer({size:a*o,usage:GPUBufferUsage.COPY_DST|GPUBufferUsage.MAP_READ}),c=n.createCommandEncoder();c.copyTextureToBuffer({texture:i},{buffer:s,bytesPerRow:a},[r,o]),n.queue.submit([c.finish()]),await s.mapAsync(GPUMapMode.READ);const l=new Uint8Array(s.getMappedRange()),d=new Uint8Array(4*r*o),m=this.format.startsWith("bgra");for(let g=0;g<o;g++)for(let h=0;h<r;h++){const p=g*a+4*h,b=4*(g*r+h);d[b]=l[p+(m?2:0)],d[b+1]=l[p+1],d[b+2]=l[p+(m?0:2)],d[b+3]=l[p+3]}return s.unmap(),s.destroy(),i.destroy(),{width:r,height:o,data:d}}draw(t,n){const{width:r,height:o}=t;(this.canvas.width!==r||this.canvas.height!==o)&&(this.canvas.width=r,this.canvas.height=o),this.ensureTargets(r,o);const i=this.device,a=kt(t.model)<0?Le:0;for(const h of this.parts)i.queue.writeBuffer(h.uniforms,0,Ae(t,h.baseColor,Q|a));i.queue.writeBuffer(this.bgUniforms,0,Ae(t,[1,1,1,1],Q));const s=Oe(t.camera),c=Se(t.envRotation),l=new Float32Array(28);l.set([...s.right,0,...s.up,0,...s.forward,0],0),l.set([...c[0],0,...c[1],0,...c[2],0],12),l.set([r,o,s.tanHalf,t.camera.aspect],24),i.queue.writeBuffer(this.bgParams,0,l);const d=i.createCommandEncoder();if(t.showBackground){const h=d.beginComputePass();h.setPipeline(this.bgCompute),h.setBindGroup(0,this.bgBinds.compute),h.dispatchWorkgroups(Math.ceil(r/8),Math.ceil(o/8)),h.end()}const m=t.clear.map(h=>Math.min(Math.max(h,0),1)),g=d.beginRenderPass({colorAttachments:[{view:n,loadOp:"clear",storeOp:"store",clearValue:{r:m[0],g:m[1],b:m[2],a:1}}],depthStencilAttachment:{view:this.depth.createView(),depthLoadOp:"clear",depthClearValue:1,depthStoreOp:"discard"}});t.showBackground&&(g.setPipeline(this.bgDraw),g.setBindGroup(0,this.bgBinds.draw),g.draw(3)),g.setPipeline(this.surface);for(const h of this.parts)g.setBindGroup(0,h.bind),g.setVertexBuffer(0,h.pos),g.setVertexBuffer(1,h.nrm),g.setVertexBuffer(2,h.uv),g.setIndexBuffer(h.idx,"uint32"),g.drawIndexed(h.count);g.end(),i.queue.submit([d.finish()])}}function Dt(e){const t=new URLSearchParams(e).get("backend");return t==="webgpu"||t==="webgl2"?t:"auto"}function $t(e){return new URLSearchParams(e).get("present")==="readback"}async function zt(e,t,n=!1){if(t==="webgl2")return{renderer:new Te(e),note:""};try{return{renderer:await pe.create(e,n),note:""}}catch(r){if(t==="webgpu")throw new Error(`WebGPU was asked for (?backend=webgpu) but is not usable: ${r instanceof Error?r.message:r}`);const o=e.cloneNode(!1);return e.replaceWith(o),{renderer:new Te(o),note:`WebGPU unavailable (${r instanceof Error?r.message:r}); using WebGL2`}}}function Wt(e){const t=[1/0,1/0,1/0],n=[-1/0,-1/0,-1/0];for(const i of e)for(let a=0;a<i.positions.length;a+=3)for(let s=0;s<3;s++)t[s]=Math.min(t[s],i.positions[a+s]),n[s]=Math.max(n[s],i.positions[a+s]);if(!(t[0]<=n[0]))return{center:[0,0,0],radius:1};const r=[0,1,2].map(i=>(t[i]+n[i])/2),o=Math.hypot(n[0]-t[0],n[1]-t[1],n[2]-t[2])/2;return{center:r,radius:o>0?o:1}}const Vt=1179937895,jt=1313821514,Ht=5130562,Xt={SCALAR:1,VEC2:2,VEC3:3,VEC4:4,MAT4:16},qt={5120:1,5121:1,5122:2,5123:2,5125:4,5126:4};function Yt(e,t){const n=new DataView(e.buffer,e.byteOffset,e.byteLength);if(e.length>=12&&n.getUint32(0,!0)===Vt){const a=n.getUint32(4,!0);if(a!==2)throw new Error(`${t}: glTF binary version ${a}, only version 2 is read`);const s=Math.min(n.getUint32(8,!0),e.length);let c=12,l=null,d=null;for(;c+8<=s;){const g=n.getUint32(c,!0),h=n.getUint32(c+4,!0),p=c+8;if(p+g>s)throw new Error(`${t}: GLB chunk runs past the end of the file`);const b=e.subarray(p,p+g);h===jt&&!l?l=Re(new TextDecoder().decode(b),t):h===Ht&&!d&&(d=b),c=p+g+(4-g%4)%4}if(!l)throw new Error(`${t}: GLB file has no JSON chunk`);const m=(l.buffers??[]).map((g,h)=>{if(g.uri===void 0){if(!d)throw new Error(`${t}: buffer ${h} refers to a BIN chunk the file does not have`);return d}return de(g.uri,t,h)});return{json:l,buffers:m}}const r=new TextDecoder().decode(e);if(!r.trimStart().startsWith("{"))throw new Error(`${t}: neither a GLB file nor glTF JSON`);const o=Re(r,t),i=(o.buffers??[]).map((a,s)=>de(a.uri,t,s));return{json:o,buffers:i}}function Re(e,t){try{const n=JSON.parse(e);if(typeof n!="object"||n===null)throw new Error("not an object");return n}catch(n){throw new Error(`${t}: glTF JSON does not parse (${n.message})`)}}function de(e,t,n){if(typeof e!="string")throw new Error(`${t}: buffer ${n} has no data`);const r=/^data:[^;,]*;base64,(.*)$/s.exec(e);if(!r)throw new Error(`${t}: buffer ${n} is the external file '${e}'; drop a .glb (everything in one file) instead`);const o=atob(r[1]),i=new Uint8Array(o.length);for(let a=0;a<o.length;a++)i[a]=o.charCodeAt(a);return i}function q(e,t,n,r){const o=e.json.accessors?.[t];if(!o)throw new Error(`${n}: accessor ${t} does not exist`);const i=Xt[o.type],a=qt[o.componentType];if(!i||!a)throw new Error(`${n}: accessor ${t} has an unknown type ${o.type}/${o.componentType}`);if(r!==void 0&&i!==r)throw new Error(`${n}: accessor ${t} is ${o.type}, expected ${r} components`);const s=o.count,c=new Float64Array(s*i);if(o.bufferView===void 0)return{data:c,count:s,comps:i};if(o.sparse)throw new Error(`${n}: sparse accessors are not supported`);const l=e.json.bufferViews?.[o.bufferView];if(!l)throw new Error(`${n}: bufferView ${o.bufferView} does not exist`);const d=e.buffers[l.buffer];if(!d)throw new Error(`${n}: buffer ${l.buffer} does not exist`);const m=l.byteStride??i*a,g=(l.byteOffset??0)+(o.byteOffset??0),h=g+(s-1)*m+i*a;if(s>0&&(h>d.length||h>(l.byteOffset??0)+l.byteLength))throw new Error(`${n}: accessor ${t} reads past the end of its buffer`);const p=new DataView(d.buffer,d.byteOffset,d.byteLength),b=o.normalized===!0;for(let w=0;w<s;w++)for(let E=0;E<i;E++){const _=g+w*m+E*a;let y;switch(o.componentType){case 5126:y=p.getFloat32(_,!0);break;case 5125:y=p.getUint32(_,!0);break;case 5123:y=p.getUint16(_,!0),b&&(y/=65535);break;case 5122:y=p.getInt16(_,!0),b&&(y=Math.max(y/32767,-1));break;case 5121:y=p.getUint8(_),b&&(y/=255);break;default:y=p.getInt8(_),b&&(y=Math.max(y/127,-1));break}c[w*i+E]=y}return{data:c,count:s,comps:i}}const Kt=[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1];function Jt(e,t){const n=new Array(16).fill(0);for(let r=0;r<4;r++)for(let o=0;o<4;o++)for(let i=0;i<4;i++)n[4*r+o]+=e[4*i+o]*t[4*r+i];return n}function Qt(e){if(Array.isArray(e.matrix)&&e.matrix.length===16)return e.matrix.map(Number);const[t,n,r]=e.translation??[0,0,0],[o,i,a,s]=e.rotation??[0,0,0,1],[c,l,d]=e.scale??[1,1,1],m=[1-2*(i*i+a*a),2*(o*i+a*s),2*(o*a-i*s),2*(o*i-a*s),1-2*(o*o+a*a),2*(i*a+o*s),2*(o*a+i*s),2*(i*a-o*s),1-2*(o*o+i*i)];return[m[0]*c,m[1]*c,m[2]*c,0,m[3]*l,m[4]*l,m[5]*l,0,m[6]*d,m[7]*d,m[8]*d,0,t,n,r,1]}function Zt(e,t){const n=Yt(e,t),r=n.json,o=[],i=(c,l,d)=>{const m=r.nodes?.[c];if(!m||d>64)return;const g=Jt(l,Qt(m));if(m.mesh!==void 0){const h=r.meshes?.[m.mesh];if(!h)throw new Error(`${t}: node ${c} refers to a missing mesh`);for(const p of h.primitives??[]){const b=en(n,p,g,t);b&&o.push(b)}}for(const h of m.children??[])i(h,g,d+1)},s=r.scenes?.[r.scene??0]?.nodes??(r.nodes??[]).map((c,l)=>l);for(const c of s)i(c,Kt,0);if(o.length===0)throw new Error(`${t}: no triangle meshes found`);return{parts:o,doc:n}}function en(e,t,n,r){if((t.mode??4)!==4)return null;const i=t.attributes??{};if(i.POSITION===void 0)return null;const a=q(e,i.POSITION,r,3),s=a.count;let c;if(t.indices!==void 0){const _=q(e,t.indices,r,1);c=Uint32Array.from(_.data);for(const y of c)if(y>=s)throw new Error(`${r}: index ${y} is past the ${s} vertices`)}else c=Uint32Array.from({length:s-s%3},(_,y)=>y);const l=new Float32Array(3*s);for(let _=0;_<s;_++){const y=a.data[3*_],A=a.data[3*_+1],re=a.data[3*_+2];for(let P=0;P<3;P++)l[3*_+P]=n[P]*y+n[4+P]*A+n[8+P]*re+n[12+P]}let d;if(i.NORMAL!==void 0){const _=q(e,i.NORMAL,r,3),y=nn(n);d=new Float32Array(3*s);for(let A=0;A<s;A++){const re=_.data[3*A],P=_.data[3*A+1],qe=_.data[3*A+2],C=[0,1,2].map(ie=>y[ie][0]*re+y[ie][1]*P+y[ie][2]*qe),oe=Math.hypot(C[0],C[1],C[2])||1;d.set([C[0]/oe,C[1]/oe,C[2]/oe],3*A)}}else d=rn(l,c);if(tn(n)<0)for(let _=0;_+2<c.length;_+=3)[c[_+1],c[_+2]]=[c[_+2],c[_+1]];const m=new Float32Array(2*s);if(i.TEXCOORD_0!==void 0){const _=q(e,i.TEXCOORD_0,r,2);m.set(_.data)}const h=(t.material!==void 0?e.json.materials?.[t.material]:void 0)?.pbrMetallicRoughness??{},p=h.baseColorFactor??[1,1,1,1],b=[p[0],p[1],p[2],p[3]].map(Number);let w;const E=h.baseColorTexture?.index;return E!==void 0&&i.TEXCOORD_0!==void 0&&(w=e.json.textures?.[E]?.source),{positions:l,normals:d,uvs:m,indices:c,baseColor:b,image:w}}function tn(e){return e[0]*(e[5]*e[10]-e[9]*e[6])-e[4]*(e[1]*e[10]-e[9]*e[2])+e[8]*(e[1]*e[6]-e[5]*e[2])}function nn(e){const t=[[e[0],e[4],e[8]],[e[1],e[5],e[9]],[e[2],e[6],e[10]]],n=(r,o)=>{const i=[0,1,2].filter(c=>c!==r),a=[0,1,2].filter(c=>c!==o),s=t[i[0]][a[0]]*t[i[1]][a[1]]-t[i[0]][a[1]]*t[i[1]][a[0]];return(r+o)%2?-s:s};return[0,1,2].map(r=>[0,1,2].map(o=>n(r,o)))}function rn(e,t){const n=new Float32Array(e.length);for(let r=0;r+2<t.length;r+=3){const[o,i,a]=[t[r],t[r+1],t[r+2]],s=[0,1,2].map(d=>e[3*i+d]-e[3*o+d]),c=[0,1,2].map(d=>e[3*a+d]-e[3*o+d]),l=[s[1]*c[2]-s[2]*c[1],s[2]*c[0]-s[0]*c[2],s[0]*c[1]-s[1]*c[0]];for(const d of[o,i,a])for(let m=0;m<3;m++)n[3*d+m]+=l[m]}for(let r=0;r<n.length;r+=3){const o=Math.hypot(n[r],n[r+1],n[r+2])||1;n[r]/=o,n[r+1]/=o,n[r+2]/=o}return n}function on(e,t){const n=e.json.images?.[t];if(!n)return null;if(n.bufferView!==void 0){const r=e.json.bufferViews?.[n.bufferView],o=r&&e.buffers[r.buffer];if(!o)return null;const i=r.byteOffset??0;return{bytes:o.subarray(i,i+r.byteLength),mime:n.mimeType??"image/png"}}if(typeof n.uri=="string"&&n.uri.startsWith("data:")){const r=/^data:([^;,]*)/.exec(n.uri)?.[1]||"image/png";return{bytes:de(n.uri,"image",t),mime:r}}return null}async function an(e,t){const{parts:n,doc:r}=Zt(e,t),o=new Map;for(const a of n)if(a.image!==void 0){if(!o.has(a.image)){const s=on(r,a.image);let c=null;if(s&&typeof createImageBitmap=="function")try{c=await createImageBitmap(new Blob([s.bytes],{type:s.mime}),{colorSpaceConversion:"none",premultiplyAlpha:"none"})}catch{c=null}o.set(a.image,c)}a.texture=o.get(a.image)??null}const i=Wt(n);return{name:t,parts:n,center:i.center,radius:i.radius}}function sn(e){return!Number.isFinite(e)||e===0?"0":String(Number(e.toPrecision(7)))}function he(e,t=3){return Number.isFinite(e)?String(Number(e.toPrecision(t))):String(e)}function ee(e){return`${(100*e).toFixed(e<.01?2:1)}%`}const Me=["red","green","blue"],be=(e,t,n)=>.2126*e+.7152*t+.0722*n;class cn{constructor(t,n,r){this.table=t,this.hooks=r;const o=t.tBodies[0];n.forEach((i,a)=>{const s=document.createElement("tr"),c=document.createElement("th");c.scope="row",c.textContent=i,s.appendChild(c);const l=[],d=[];for(let h=0;h<3;h++){const p=document.createElement("td");p.className=`ch ch${h}`;const b=document.createElement("input");b.type="range",b.setAttribute("aria-label",`${i} ${Me[h]} slider`),b.dataset.i=String(a),b.dataset.ch=String(h);const w=document.createElement("input");w.type="number",w.step="any",w.className="coeff",w.setAttribute("aria-label",`${i} ${Me[h]} value`),w.dataset.i=String(a),w.dataset.ch=String(h),b.addEventListener("input",()=>this.edit(a,h,Number(b.value))),w.addEventListener("change",()=>{const E=Number(w.value);if(w.value.trim()===""||!Number.isFinite(E)){w.setCustomValidity("enter a number"),w.reportValidity();return}w.setCustomValidity(""),this.edit(a,h,E)}),p.append(w,b),s.appendChild(p),l.push(b),d.push(w)}const m=document.createElement("td"),g=document.createElement("button");g.type="button",g.textContent="only",g.className="only",g.setAttribute("aria-pressed","false"),g.setAttribute("aria-label",`${i} only: set every other coefficient to zero`),g.addEventListener("click",()=>r.onOnly(a)),m.appendChild(g),s.appendChild(m),o.appendChild(s),this.sliders.push(l),this.numbers.push(d),this.only.push(g)})}table;hooks;sliders=[];numbers=[];only=[];range=1;mode="rgb";edit(t,n,r){this.hooks.onEdit(t,this.mode==="grey"?-1:n,r)}setMode(t){this.mode=t,this.table.classList.toggle("grey",t==="grey"),this.table.tHead.rows[0].cells[1].textContent=t==="grey"?"grey":"R"}setRange(t){this.range=t>0&&Number.isFinite(t)?t:1;for(const n of this.sliders)for(const r of n)r.min=String(-this.range),r.max=String(this.range),r.step=String(this.range/1e3)}show(t){for(let n=0;n<9;n++)for(let r=0;r<3;r++){const o=this.mode==="grey"?be(t[3*n],t[3*n+1],t[3*n+2]):t[3*n+r],i=this.numbers[n][r];document.activeElement!==i&&(i.value=sn(o)),i.dataset.value=String(o),this.sliders[n][r].value=String(o)}}setOnly(t){this.only.forEach((n,r)=>n.setAttribute("aria-pressed",String(r===t)))}}class ln{constructor(t,n){this.formats=t,this.text=n,this.current=t[0].id;const r=document.getElementById("export-tabs");t.forEach((o,i)=>{const a=document.createElement("button");a.type="button",a.role="tab",a.id=`export-${o.id}`,a.textContent=o.label,a.addEventListener("click",()=>this.select(o.id)),a.addEventListener("keydown",l=>{const d=l.key==="ArrowRight"?1:l.key==="ArrowLeft"?-1:0;if(!d)return;const m=t[(i+d+t.length)%t.length].id;this.select(m),this.tabs.get(m).focus()});const s=document.createElement("button");s.type="button",s.className="copy-one",s.id=`copy-${o.id}`,s.textContent="copy",s.title=`Copy the ${o.label} export`,s.setAttribute("aria-label",`Copy the ${o.label} export`),s.addEventListener("click",()=>{this.copy(o.id)});const c=document.createElement("span");c.className="tab-group",c.append(a,s),r.appendChild(c),this.tabs.set(o.id,a)}),document.getElementById("copy").addEventListener("click",()=>{this.copy(this.current)}),this.select(this.current)}formats;text;current;tabs=new Map;select(t){this.current=t;for(const[n,r]of this.tabs)r.setAttribute("aria-selected",String(n===t)),r.tabIndex=n===t?0:-1;this.refresh()}refresh(){const t=document.getElementById("export-text");let n;try{n=this.text(this.current)}catch(r){n=`export failed: ${r instanceof Error?r.message:String(r)}`}t.value=n}async copy(t){t!==this.current&&this.select(t);const n=document.getElementById("export-text"),r=document.getElementById("copy-status"),o=this.formats.find(i=>i.id===t)?.label??t;try{await navigator.clipboard.writeText(n.value),r.textContent=`${o} copied`}catch{n.select();const i=document.execCommand("copy");r.textContent=i?`${o} copied`:"copy failed: select the text and press Ctrl+C"}}}function se(e,t){document.getElementById(e).getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(t),le,ue),0,0)}function un(e,t,n,r,o){if(se("irr-sh",ve(e,n/Math.PI,r)),t){se("irr-exact",ve(t,n/Math.PI,r));let i=0;for(const a of t)i=Math.max(i,a);se("irr-err",st(e,t,o*i))}}const ze=()=>document.getElementById("error"),fn=()=>document.getElementById("messages");function X(e){const t=ze();t.textContent=e,t.hidden=!1}function We(){const e=ze();e.textContent="",e.hidden=!0}function dn(e){fn().replaceChildren(...e.map(n=>{const r=document.createElement("p");return r.className="warning",r.textContent=`warning: ${n}`,r}))}function Ve(e){return e instanceof Error?e.message:String(e)}function hn(e,t,n){const r=new Map;let o=0;const i=()=>t.pitchDeg=Math.max(-89,Math.min(89,t.pitchDeg)),a=()=>t.zoom=Math.max(.3,Math.min(5,t.zoom));e.addEventListener("pointerdown",c=>{e.setPointerCapture(c.pointerId),r.set(c.pointerId,{x:c.clientX,y:c.clientY})}),e.addEventListener("pointermove",c=>{const l=r.get(c.pointerId);if(l){if(r.size===2){const[d,m]=[...r.values()],g=Math.hypot(d.x-m.x,d.y-m.y);r.set(c.pointerId,{x:c.clientX,y:c.clientY});const[h,p]=[...r.values()],b=Math.hypot(h.x-p.x,h.y-p.y);o&&g>0&&(t.zoom*=g/b),o=b,a()}else t.yawDeg-=(c.clientX-l.x)*.4,t.pitchDeg+=(c.clientY-l.y)*.4,i(),r.set(c.pointerId,{x:c.clientX,y:c.clientY});n()}});const s=c=>{r.delete(c.pointerId),o=0};e.addEventListener("pointerup",s),e.addEventListener("pointercancel",s),e.addEventListener("wheel",c=>{c.preventDefault(),t.zoom*=Math.exp(c.deltaY*.001),a(),n()},{passive:!1}),e.addEventListener("keydown",c=>{const l=c.shiftKey?15:5;switch(c.key){case"ArrowLeft":t.yawDeg-=l;break;case"ArrowRight":t.yawDeg+=l;break;case"ArrowUp":t.pitchDeg+=l;break;case"ArrowDown":t.pitchDeg-=l;break;case"+":case"=":t.zoom/=1.1;break;case"-":case"_":t.zoom*=1.1;break;case"0":Object.assign(t,Ce());break;default:return}c.preventDefault(),i(),a(),n()})}const mn=["R","G","B"];class gn{constructor(t,n,r){this.set=t,this.get=n,this.rotation=r;const o=document.getElementById("window-panel");o.innerHTML=`
      <fieldset>
        <legend>Window (de-ringing)</legend>
        <label>Family <select id="win-family">
          <option value="hann">Hann</option>
          <option value="lanczos">Lanczos</option>
          <option value="sinc4">sinc⁴ (Filament cmgen)</option>
        </select></label>
        <label>Cutoff (bands) <input id="win-cutoff" type="number" min="0.5" max="64" step="0.1" value="4"></label>
        <button id="win-apply" type="button">Apply</button>
        <button id="win-auto" type="button">Mildest window with E ≥ 0</button>
        <p id="win-note" class="info" role="status"></p>
      </fieldset>`,this.note=document.getElementById("win-note"),this.family=document.getElementById("win-family"),this.cutoff=document.getElementById("win-cutoff"),document.getElementById("win-apply").addEventListener("click",()=>this.apply()),document.getElementById("win-auto").addEventListener("click",()=>this.auto())}set;get;rotation;warn=document.getElementById("ringing");note;family;cutoff;report(t,n,r){const o=wt(t,n);this.note.textContent=`${r}: irradiance energy ${ee(o[0])}, largest change ${ee(o[2])} of the peak E`}apply(){const t=Number(this.cutoff.value);if(!(t>0)){this.note.textContent="the cutoff must be a positive number of bands";return}const n=this.get(),r=pt(n,this.family.value,t);this.set(Float64Array.from(r)),this.report(n,r,`${this.family.value} window, cutoff ${t}`)}auto(){const t=this.get();try{const n=bt(t,this.family.value),r=n[0];if(Number.isNaN(r)){this.note.textContent="E(n) is already >= 0 everywhere: no window needed";return}const o=Float64Array.from(n.subarray(1,28));this.cutoff.value=String(Number(r.toPrecision(4))),this.set(o),this.report(t,o,`${this.family.value} window, cutoff ${he(r,4)} (mildest with E >= 0)`)}catch(n){this.note.textContent=n instanceof Error?n.message:String(n)}}update(t){const n=ft(t),r=[0,1,2].filter(a=>n[4*a]<0);if(document.body.dataset.minIrradiance=String(Math.min(n[0],n[4],n[8])),r.length===0){this.warn.hidden=!0;return}const o=r.map(a=>`${mn[a]} ${he(n[4*a],4)} toward (${[1,2,3].map(s=>n[4*a+s].toFixed(2)).join(", ")})`);this.warn.hidden=!1;const i=this.rotation();this.warn.textContent=`The minimum irradiance is negative: ${o.join("; ")}${i.yaw||i.pitch?" (rotated frame)":""}. Nine coefficients ring below zero opposite a bright, small light; a window (below) trades a little sharpness for E ≥ 0.`}}const pn=[{id:"threejs",label:"three.js"},{id:"babylon",label:"Babylon.js"},{id:"gltf",label:"glTF"},{id:"json",label:"JSON"},{id:"glsl",label:"GLSL"},{id:"wgsl",label:"WGSL"}],x=e=>document.getElementById(e),f=new Nt;let U,je,He,V,te=1,F=0,me=0,R=null,Pe=0;const ge=new Map;function bn(e,t,n,r,o){return new Promise(i=>{const a=te++;ge.set(a,i),ne({type:"bench",id:a,bytes:e,name:t,width:n,height:r,runs:o},[e])})}function L(e){x("busy").hidden=!e,document.body.dataset.state=e?"loading":"ready"}function ne(e,t=[]){V.postMessage(e,t)}function Xe(){V=new Worker(new URL(""+new URL("worker-Cp38OY_O.js",import.meta.url).href,import.meta.url),{type:"module"}),V.onmessage=e=>wn(e.data),V.onerror=e=>{X(`worker failed: ${e.message}`),L(!1)}}function wn(e){switch(e.type){case"loaded":{if(e.id!==F)return;f.info=e.info,f.original=e.coeffs,f.coeffs=Float64Array.from(e.coeffs),f.exact=e.exact,f.exactFor={yaw:f.yaw,pitch:f.pitch},R=null,U.setOnly(null),f.renderer.setEnvironment(e.background,2*ye,ye),_n();const t=Math.max(Math.abs(e.coeffs[0]),Math.abs(e.coeffs[1]),Math.abs(e.coeffs[2]));U.setRange(1.5*t),dn(e.info.warnings),We();const n=e.info;x("map-info").textContent=`${n.name}: ${n.format}, ${n.width}x${n.height} ${n.layout}; projected in ${n.projectMs.toFixed(1)} ms (wasm, one thread); solid angle sum ${n.solidAngleSum.toFixed(6)} (4π = 12.566371)`,document.body.dataset.map=n.name,T(),L(!1);break}case"exact":if(e.id!==me)return;f.exact=e.exact,f.exactFor={yaw:e.yaw,pitch:e.pitch},T();break;case"error":{e.id===F&&L(!1),X(e.message),/unreachable|RuntimeError/.test(e.message)&&(V.terminate(),Xe());break}case"bench":ge.get(e.id)?.(e),ge.delete(e.id);break}}function _n(){const e=f.original,t=be(e[0],e[1],e[2])/(2*Math.sqrt(Math.PI)),n=t>0?Math.round(10*Math.log2(.5/t))/10:0;f.exposureStops=Math.max(-10,Math.min(10,n)),x("exposure").value=String(f.exposureStops),x("exposure-out").textContent=f.exposureStops.toFixed(1)}function T(){f.lightingChanged(),U.show(f.coeffs);const e={linear:0,reinhard:1,aces:2}[f.tonemap],t=f.exactFor.yaw===f.yaw&&f.exactFor.pitch===f.pitch;un(f.shMap,f.exact,f.exposure,e,.1);const n=f.stats;x("irr-stats").textContent=f.exact?`nine-term vs exact: mean |ΔE| = ${ee(n.mean)}, max = ${ee(n.max)} of the total intensity Φ (as sh9 compare)${t?"":" (exact map updating…)"}`:"",He.update(f.effective),je.refresh(),document.body.dataset.revision=String(Number(document.body.dataset.revision??0)+1)}function yn(){clearTimeout(Pe),Pe=window.setTimeout(()=>{me=te++,ne({type:"exact",id:me,yaw:f.yaw,pitch:f.pitch})},120)}async function Ue(e){const t=e.name;try{const n=await e.arrayBuffer();if(/\.(glb|gltf)$/i.test(t)){const r=await an(new Uint8Array(n),t);f.meshes.mesh=r;const o=x("object").querySelector("option[value=mesh]");o.disabled=!1,o.textContent=`mesh: ${t}`,x("object").value="mesh",f.setObject("mesh"),We();return}we(n,t)}catch(n){X(Ve(n))}}let J=null;function we(e,t){J={bytes:e.slice(0),name:t},L(!0),F=te++;const n=x("layout").value||void 0,r=x("sanitize").checked;ne({type:"load",id:F,bytes:e,name:t,layout:n,sanitize:r,yaw:f.yaw,pitch:f.pitch},[e])}function vn(e,t,n){for(const r of t<0?[0,1,2]:[t])f.coeffs[3*e+r]=n;T()}function xn(e){if(R&&R.i===e)f.coeffs=R.coeffs,R=null,U.setOnly(null);else{const t=R?R.coeffs:Float64Array.from(f.coeffs);R={i:e,coeffs:t},f.coeffs=new Float64Array(27);for(let n=0;n<3;n++)f.coeffs[3*e+n]=t[3*e+n];U.setOnly(e)}T()}function En(){const e=t=>x(t);e("file").addEventListener("change",()=>{const t=e("file").files?.[0];t&&Ue(t),e("file").value=""}),document.addEventListener("dragover",t=>{t.preventDefault(),document.body.classList.add("dragging")}),document.addEventListener("dragleave",()=>document.body.classList.remove("dragging")),document.addEventListener("drop",t=>{t.preventDefault(),document.body.classList.remove("dragging");const n=t.dataTransfer?.files?.[0];n&&Ue(n)});for(const t of["layout","sanitize"])x(t).addEventListener("change",()=>{J&&we(J.bytes,J.name)});e("exposure").addEventListener("input",()=>{f.exposureStops=Number(e("exposure").value),x("exposure-out").textContent=f.exposureStops.toFixed(1),T()}),x("tonemap").addEventListener("change",()=>{f.tonemap=x("tonemap").value,T()});for(const t of["yaw","pitch"])e(t).addEventListener("input",()=>{f[t]=Number(e(t).value),x(`${t}-out`).textContent=`${f[t]}°`,T(),yn()});e("background").addEventListener("change",()=>{f.showBackground=e("background").checked,f.requestFrame()}),x("object").addEventListener("change",()=>f.setObject(x("object").value)),x("reset-view").addEventListener("click",()=>{Object.assign(f.orbit,{yawDeg:0,pitchDeg:0,zoom:1}),f.requestFrame()}),x("reset").addEventListener("click",()=>{f.coeffs=Float64Array.from(f.original),R=null,U.setOnly(null),T()}),x("zero").addEventListener("click",()=>{f.coeffs=new Float64Array(27),R=null,U.setOnly(null),T()});for(const t of document.querySelectorAll("input[name=mode]"))t.addEventListener("change",()=>{const n=t.value;if(n==="grey")for(let r=0;r<9;r++){const o=be(f.coeffs[3*r],f.coeffs[3*r+1],f.coeffs[3*r+2]);f.coeffs.fill(o,3*r,3*r+3)}U.setMode(n),T()});new ResizeObserver(()=>f.requestFrame()).observe(f.canvas())}async function Tn(){try{const e=await fetch("api/probe");if(e.status===200){const t=decodeURIComponent(e.headers.get("x-sh9-name")??"probe");we(await e.arrayBuffer(),t);return}}catch{}L(!0),F=te++,ne({type:"embedded",id:F,yaw:f.yaw,pitch:f.pitch})}async function An(){L(!0),await St(),x("version").textContent=gt(),U=new cn(x("coeff-table"),at(),{onEdit:vn,onOnly:xn}),He=new gn(n=>{f.coeffs=n,T()},()=>f.coeffs,()=>({yaw:f.yaw,pitch:f.pitch})),je=new ln(pn,n=>lt(n,f.effective,f.info?.name??"sh9 viewer",Rn()));const{renderer:e,note:t}=await zt(f.canvas(),Dt(location.search),$t(location.search));f.setRenderer(e),e.onLost=n=>X(n),document.body.dataset.backend=e.kind,x("status").textContent=`${e.kind==="webgpu"?"WebGPU":"WebGL2"} — ${e.description}${t?` — ${t}`:""}`,hn(f.canvas(),f.orbit,()=>f.requestFrame()),En(),Xe(),await Tn()}function Rn(){const e=[];return f.coeffs.some((n,r)=>n!==f.original[r])&&e.push("coefficients edited in the sh9 viewer"),(f.yaw||f.pitch)&&e.push(`environment rotated: yaw ${f.yaw} deg about +y, then pitch ${f.pitch} deg about +x (R = Ry(yaw) Rx(pitch))`),e}An().catch(e=>{X(`the viewer could not start: ${Ve(e)}`),document.body.dataset.state="failed"});async function Mn(){const e=await f.renderer.capture(f.frame());let t="";for(let n=0;n<e.data.length;n+=32768)t+=String.fromCharCode(...e.data.subarray(n,n+32768));return{width:e.width,height:e.height,rgba:btoa(t)}}window.sh9={app:f,fmtShort:he,bench:bn,capture:Mn,idle:()=>f.renderer.idle()};
