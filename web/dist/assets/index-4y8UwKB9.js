(function(){const t=document.createElement("link").relList;if(t&&t.supports&&t.supports("modulepreload"))return;for(const o of document.querySelectorAll('link[rel="modulepreload"]'))r(o);new MutationObserver(o=>{for(const i of o)if(i.type==="childList")for(const s of i.addedNodes)s.tagName==="LINK"&&s.rel==="modulepreload"&&r(s)}).observe(document,{childList:!0,subtree:!0});function n(o){const i={};return o.integrity&&(i.integrity=o.integrity),o.referrerPolicy&&(i.referrerPolicy=o.referrerPolicy),o.crossOrigin==="use-credentials"?i.credentials="include":o.crossOrigin==="anonymous"?i.credentials="omit":i.credentials="same-origin",i}function r(o){if(o.ep)return;o.ep=!0;const i=n(o);fetch(o.href,i)}})();const B=(e,t)=>e[0]*t[0]+e[1]*t[1]+e[2]*t[2],ye=(e,t)=>[e[0]+t[0],e[1]+t[1],e[2]+t[2]],Be=(e,t)=>[e[0]-t[0],e[1]-t[1],e[2]-t[2]],K=(e,t)=>[e[0]*t,e[1]*t,e[2]*t],Qe=(e,t)=>[e[1]*t[2]-e[2]*t[1],e[2]*t[0]-e[0]*t[2],e[0]*t[1]-e[1]*t[0]],Oe=e=>Math.sqrt(B(e,e));function Ze(e){const t=Oe(e);return t>0?K(e,1/t):[0,0,1]}function Se(){return[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}function et(e,t){const n=Se();for(let r=0;r<4;r++)for(let o=0;o<4;o++){let i=0;for(let s=0;s<4;s++)i+=e[r][s]*t[s][o];n[r][o]=i}return n}function ae(e){const t=new Float32Array(16);for(let n=0;n<4;n++)for(let r=0;r<4;r++)t[4*n+r]=e[r][n];return t}function tt(e){return[[e[0],e[1],e[2]],[e[3],e[4],e[5]],[e[6],e[7],e[8]]]}function nt(e){return[0,1,2].map(t=>[0,1,2].map(n=>e[n][t]))}function rt(e){const t=e[0][0],n=e[0][1],r=e[0][2],o=e[1][0],i=e[1][1],s=e[1][2],a=e[2][0],c=e[2][1],l=e[2][2],u=i*l-s*c,h=-(o*l-s*a),_=o*c-i*a,g=t*u+n*h+r*_,m=g!==0?1/g:0;return[[u*m,h*m,_*m,0],[-(n*l-r*c)*m,(t*l-r*a)*m,-(t*c-n*a)*m,0],[(n*s-r*i)*m,-(t*s-r*o)*m,(t*i-n*o)*m,0],[0,0,0,1]]}const Le=()=>({yawDeg:0,pitchDeg:0,zoom:1,fovDeg:40}),Ee=.95,ot=1.05;function it(e,t,n,r,o,i,s){const[a,c]=[Ee*i,Ee*s];let l=0;for(let u=0;u<8;u++){const h=[u&1?e.max[0]:e.min[0],u&2?e.max[1]:e.min[1],u&4?e.max[2]:e.min[2]],_=Be(h,t),g=B(_,o);l=Math.max(l,Math.abs(B(_,n))/a-g,Math.abs(B(_,r))/c-g)}return Math.max(l,ot*De(e))}const De=e=>.5*Oe(Be(e.max,e.min));function st(e,t,n,r){const o=Math.max(n,1)/Math.max(r,1),i=Math.min(Math.max(e.fovDeg,1),170),s=Math.tan(i*Math.PI/360),a=Math.max(De(t),1e-6),c=K(ye(t.min,t.max),.5),l=e.yawDeg*Math.PI/180,u=Math.min(Math.max(e.pitchDeg,-90),90)*Math.PI/180,h=[Math.cos(u)*Math.sin(l),Math.sin(u),Math.cos(u)*Math.cos(l)],_=K(h,-1),g=[Math.cos(l),0,-Math.sin(l)],m=Ze(Qe(g,_)),p=Math.max(it(t,c,g,m,_,s*o,s)*e.zoom,1e-6),v=ye(c,K(h,p)),E=(p+a)*1.01+.001,b=Math.max(p-a,E*1e-4)*.99;return{eye:v,right:g,up:m,forward:_,fovYDeg:i,aspect:o,near:b,far:E}}function at(e){const{right:t,up:n,forward:r,eye:o}=e;return[[t[0],t[1],t[2],-B(t,o)],[n[0],n[1],n[2],-B(n,o)],[-r[0],-r[1],-r[2],B(r,o)],[0,0,0,1]]}function ct(e){const t=1/Math.tan(e.fovYDeg*Math.PI/360),n=e.near,r=e.far;return[[t/e.aspect,0,0,0],[0,t,0,0],[0,0,r/(n-r),n*r/(n-r)],[0,0,-1,0]]}const Ce=[1,1,1,1];function ut(e=96){const t=Math.max(2,Math.floor(e/2)),n=Math.max(3,e),r=(t+1)*(n+1),o=new Float32Array(3*r),i=new Float32Array(2*r);let s=0;for(let l=0;l<=t;l++){const u=Math.PI*l/t;for(let h=0;h<=n;h++){const _=2*Math.PI*h/n;o.set([Math.sin(u)*Math.sin(_),Math.cos(u),Math.sin(u)*Math.cos(_)],3*s),i.set([h/n,l/t],2*s),s++}}const a=Ge(t,n);return{name:"sphere",parts:[{positions:o,normals:o.slice(),uvs:i,indices:a,baseColor:Ce}],box:{min:[-1,-1,-1],max:[1,1,1]}}}function lt(e=96){const t=Math.max(3,Math.floor(e/2)),n=Math.max(3,e),r=.7,o=.3,i=(t+1)*(n+1),s=new Float32Array(3*i),a=new Float32Array(3*i),c=new Float32Array(2*i);let l=0;for(let h=0;h<=t;h++){const _=-(2*Math.PI*h)/t;for(let g=0;g<=n;g++){const m=2*Math.PI*g/n,p=[Math.cos(_)*Math.sin(m),Math.sin(_),Math.cos(_)*Math.cos(m)];s.set([(r+o*Math.cos(_))*Math.sin(m),o*Math.sin(_),(r+o*Math.cos(_))*Math.cos(m)],3*l),a.set(p,3*l),c.set([g/n,h/t],2*l),l++}}return{name:"torus",parts:[{positions:s,normals:a,uvs:c,indices:Ge(t,n),baseColor:Ce}],box:{min:[-1,-.3,-1],max:[1,.3,1]}}}function Ge(e,t){const n=new Uint32Array(6*e*t);let r=0;for(let o=0;o<e;o++)for(let i=0;i<t;i++){const s=o*(t+1)+i,a=s+1,c=s+t+1,l=c+1;n.set([s,c,a,a,c,l],r),r+=6}return n}const ft={linear:0,reinhard:1,aces:2},pe=2,dt=1;function ht(e){return{right:e.right,up:e.up,forward:e.forward,tanHalf:Math.tan(e.fovYDeg*Math.PI/360)}}const fe=128,de=64,Re=512;function _t(){const e=f.coeffNames();var t=Ut(e[0],e[1]);return f.__wbindgen_free(e[0],e[1]*4,4),t}function gt(e,t,n){const r=+n;let o,i,s,a;try{o=j(e,f.__wbindgen_malloc),i=w,s=j(t,f.__wbindgen_malloc),a=w}catch(u){throw s&&f.__wbindgen_free(s,a*4,4),o&&f.__wbindgen_free(o,i*4,4),u}const c=f.errorRgba8(o,i,s,a,r);var l=ke(c[0],c[1]).slice();return f.__wbindgen_free(c[0],c[1]*1,1),l}function mt(e,t,n,r,o){let a,c,l,u,h,_;try{a=j(e,f.__wbindgen_malloc),c=w,l=j(t,f.__wbindgen_malloc),u=w,h=T(o,f.__wbindgen_malloc),_=w}catch(p){throw h&&f.__wbindgen_free(h,_*8,8),l&&f.__wbindgen_free(l,u*4,4),a&&f.__wbindgen_free(a,c*4,4),p}const g=f.errorStats(a,c,l,u,128,64,h,_);if(g[3])throw P(g[2]);var m=N(g[0],g[1]).slice();return f.__wbindgen_free(g[0],g[1]*8,8),m}function pt(e,t,n,r){let o,i;try{let c,l,u,h,_,g,m,p;try{c=H(e,f.__wbindgen_malloc,f.__wbindgen_realloc),l=w,u=T(t,f.__wbindgen_malloc),h=w,_=H(n,f.__wbindgen_malloc,f.__wbindgen_realloc),g=w,m=It(r,f.__wbindgen_malloc),p=w}catch(E){throw m&&(f.__externref_drop_slice(m,p),f.__wbindgen_free(m,p*4,4)),_&&f.__wbindgen_free(_,g*1,1),u&&f.__wbindgen_free(u,h*8,8),c&&f.__wbindgen_free(c,l*1,1),E}const v=f.exportText(c,l,u,h,_,g,m,p);var s=v[0],a=v[1];if(v[3])throw s=0,a=0,P(v[2]);return o=s,i=a,z(s,a)}finally{f.__wbindgen_free(o,i,1)}}function bt(e){const t=T(e,f.__wbindgen_malloc),n=w,r=f.matrices(t,n);if(r[3])throw P(r[2]);var o=N(r[0],r[1]).slice();return f.__wbindgen_free(r[0],r[1]*8,8),o}function vt(e){const t=T(e,f.__wbindgen_malloc),n=w,r=f.minIrradiance(t,n);if(r[3])throw P(r[2]);var o=N(r[0],r[1]).slice();return f.__wbindgen_free(r[0],r[1]*8,8),o}function Ae(e,t,n){const r=+t,o=+n,i=j(e,f.__wbindgen_malloc),s=w,a=f.previewRgba8(i,s,r,o);var c=ke(a[0],a[1]).slice();return f.__wbindgen_free(a[0],a[1]*1,1),c}function wt(e,t,n){const r=+t,o=+n,i=T(e,f.__wbindgen_malloc),s=w,a=f.rotateCoeffs(i,s,r,o);if(a[3])throw P(a[2]);var c=N(a[0],a[1]).slice();return f.__wbindgen_free(a[0],a[1]*8,8),c}function xt(e,t){const n=f.rotationMatrix(e,t);var r=N(n[0],n[1]).slice();return f.__wbindgen_free(n[0],n[1]*8,8),r}function yt(e,t,n){const i=T(e,f.__wbindgen_malloc),s=w,a=f.shIrradianceMap(i,s,128,64);if(a[3])throw P(a[2]);var c=Pt(a[0],a[1]).slice();return f.__wbindgen_free(a[0],a[1]*4,4),c}function Et(){let e,t;try{const n=f.version();return e=n[0],t=n[1],z(n[0],n[1])}finally{f.__wbindgen_free(e,t,1)}}function Rt(e,t,n){const r=+n;let o,i,s,a;try{o=T(e,f.__wbindgen_malloc),i=w,s=H(t,f.__wbindgen_malloc,f.__wbindgen_realloc),a=w}catch(u){throw s&&f.__wbindgen_free(s,a*1,1),o&&f.__wbindgen_free(o,i*8,8),u}const c=f.windowApply(o,i,s,a,r);if(c[3])throw P(c[2]);var l=N(c[0],c[1]).slice();return f.__wbindgen_free(c[0],c[1]*8,8),l}function At(e,t){let n,r,o,i;try{n=T(e,f.__wbindgen_malloc),r=w,o=H(t,f.__wbindgen_malloc,f.__wbindgen_realloc),i=w}catch(c){throw o&&f.__wbindgen_free(o,i*1,1),n&&f.__wbindgen_free(n,r*8,8),c}const s=f.windowAuto(n,r,o,i);if(s[3])throw P(s[2]);var a=N(s[0],s[1]).slice();return f.__wbindgen_free(s[0],s[1]*8,8),a}function Tt(e,t){let n,r,o,i;try{n=T(e,f.__wbindgen_malloc),r=w,o=T(t,f.__wbindgen_malloc),i=w}catch(c){throw o&&f.__wbindgen_free(o,i*8,8),n&&f.__wbindgen_free(n,r*8,8),c}const s=f.windowChange(n,r,o,i);if(s[3])throw P(s[2]);var a=N(s[0],s[1]).slice();return f.__wbindgen_free(s[0],s[1]*8,8),a}function Mt(){return{__proto__:null,"./sh9_wasm_bg.js":{__proto__:null,__wbg_Error_208446807d0d1e30:function(t,n){return Error(z(t,n))},__wbg___wbindgen_string_get_7ce8eee7fd327545:function(t,n){const r=n,o=typeof r=="string"?r:void 0;var i=Nt(o)?0:H(o,f.__wbindgen_malloc,f.__wbindgen_realloc),s=w;Z().setInt32((t>>>0)+4,s,!0),Z().setInt32((t>>>0)+0,i,!0)},__wbg___wbindgen_throw_4c88d8bf264fd984:function(t,n){throw new Error(z(t,n))},__wbindgen_generic_0000000000000001:function(t,n){return z(t,n)},__wbindgen_init_externref_table:function(){const t=f.__wbindgen_externrefs;t.set(0,void 0),t.set(1024,void 0),t.set(1025,null),t.set(1026,!0),t.set(1027,!1)}}}}typeof FinalizationRegistry>"u"||new FinalizationRegistry(e=>f.__wbg_envmap_free(e,1));typeof FinalizationRegistry>"u"||new FinalizationRegistry(e=>f.__wbg_lights_free(e,1));function Ft(e){const t=f.__externref_table_alloc();return f.__wbindgen_externrefs.set(t,e),t}function Pt(e,t){return e=e>>>0,ze().subarray(e/4,e/4+t)}function N(e,t){return e=e>>>0,$e().subarray(e/8,e/8+t)}function Ut(e,t){e=e>>>0;const n=Z(),r=[];for(let o=e;o<e+4*t;o+=4)r.push(f.__wbindgen_externrefs.get(n.getUint32(o,!0)));return f.__externref_drop_slice(e,t),r}function ke(e,t){return e=e>>>0,$().subarray(e/1,e/1+t)}let I=null;function Z(){return(I===null||I.buffer.detached===!0||I.buffer.detached===void 0&&I.buffer!==f.memory.buffer)&&(I=new DataView(f.memory.buffer)),I}let C=null;function ze(){return(C===null||C.byteLength===0)&&(C=new Float32Array(f.memory.buffer)),C}let G=null;function $e(){return(G===null||G.byteLength===0)&&(G=new Float64Array(f.memory.buffer)),G}function z(e,t){return e=e>>>0,Ot($().subarray(e,e+t))}let k=null;function $(){return(k===null||k.byteLength===0)&&(k=new Uint8Array(f.memory.buffer)),k}function Nt(e){return e==null}function j(e,t){const n=t(e.length*4,4)>>>0;return ze().set(e,n/4),w=e.length,n}function T(e,t){const n=t(e.length*8,8)>>>0;return $e().set(e,n/8),w=e.length,n}function It(e,t){const n=t(e.length*4,4)>>>0;for(let r=0;r<e.length;r++){const o=Ft(e[r]);Z().setUint32(n+4*r,o,!0)}return w=e.length,n}function H(e,t,n){if(n===void 0){const a=W.encode(e),c=t(a.length,1)>>>0;return $().subarray(c,c+a.length).set(a),w=a.length,c}let r=e.length,o=t(r,1)>>>0;const i=$();let s=0;for(;s<r;s++){const a=e.charCodeAt(s);if(a>127)break;i[o+s]=a}if(s!==r){s!==0&&(e=e.slice(s)),o=n(o,r,r=s+e.length*3,1)>>>0;const a=$().subarray(o+s,o+r),c=W.encodeInto(e,a);s+=c.written,o=n(o,r,s,1)>>>0}return w=s,o}function P(e){const t=f.__wbindgen_externrefs.get(e);return f.__externref_table_dealloc(e),t}let J=new TextDecoder("utf-8",{ignoreBOM:!0});J.decode();const Bt=2146435072;let ce=0;function Ot(e){return ce+=e.length,ce>=Bt&&(J=new TextDecoder("utf-8",{ignoreBOM:!0}),J.decode(),ce=e.length),J.decode(e)}const W=new TextEncoder;"encodeInto"in W||(W.encodeInto=function(e,t){const n=W.encode(e);return t.set(n),{read:e.length,written:n.length}});let w=0,f;function St(e,t){return f=e.exports,I=null,C=null,G=null,k=null,f.__wbindgen_start(),f}async function Lt(e,t){if(typeof Response=="function"&&e instanceof Response){if(!e.ok)throw new Error(`failed to fetch Wasm: ${e.status} ${e.statusText} fetching '${e.url}'`);if(typeof WebAssembly.instantiateStreaming=="function")try{return await WebAssembly.instantiateStreaming(e,t)}catch(o){if(n(e.type)&&e.headers.get("Content-Type")!=="application/wasm")console.warn("`WebAssembly.instantiateStreaming` failed because your server does not serve Wasm with `application/wasm` MIME type. Falling back to `WebAssembly.instantiate` which is slower. Original error:\n",o);else throw o}const r=await e.arrayBuffer();return await WebAssembly.instantiate(r,t)}else{const r=await WebAssembly.instantiate(e,t);return r instanceof WebAssembly.Instance?{instance:r,module:e}:r}function n(r){switch(r){case"basic":case"cors":case"default":return!0}return!1}}let D;async function Dt(e){return f!==void 0?f:(D===void 0&&(D=Ct(e),D.catch(()=>{D=void 0})),D)}async function Ct(e){e!==void 0&&(Object.getPrototypeOf(e)===Object.prototype?{module_or_path:e}=e:console.warn("using deprecated parameters for the initialization function; pass a single object instead")),e===void 0&&(e=new URL(""+new URL("sh9_wasm_bg-BPg9I4xG.wasm",import.meta.url).href,import.meta.url));const t=Mt();(typeof e=="string"||typeof Request=="function"&&e instanceof Request||typeof URL=="function"&&e instanceof URL)&&(e=fetch(e));const{instance:n,module:r}=await Lt(await e,t);return St(n)}let Te=null;function Gt(){return Te??=Dt(),Te}class kt{renderer;orbit=Le();original=new Float64Array(27);coeffs=new Float64Array(27);info=null;yaw=0;pitch=0;exposureStops=0;tonemap="aces";showBackground=!0;object="sphere";meshes={sphere:ut(),torus:lt(),mesh:null};exact=null;exactFor={yaw:0,pitch:0};effective=new Float64Array(27);shMap=new Float32Array(3*fe*de);stats={mean:0,max:0,min:[0,0,0]};frameQueued=!1;get exposure(){return Math.pow(2,this.exposureStops)}setRenderer(t){this.renderer=t,t.setMesh(this.meshes[this.object])}setObject(t){const n=this.meshes[t];n&&(this.object=t,this.renderer.setMesh(n),this.requestFrame())}lightingChanged(){if(this.effective=Float64Array.from(wt(this.coeffs,this.yaw,this.pitch)),this.shMap=yt(this.effective),this.exact){const t=mt(this.shMap,this.exact,fe,de,this.effective);this.stats={mean:t[0],max:t[1],min:[t[2],t[3],t[4]]}}this.requestFrame()}requestFrame(){this.frameQueued||(this.frameQueued=!0,requestAnimationFrame(()=>{this.frameQueued=!1,this.draw()}))}canvas(){return document.getElementById("view")}frame(){const t=this.canvas(),n=Math.min(window.devicePixelRatio||1,2),r=Math.max(1,Math.round(t.clientWidth*n)),o=Math.max(1,Math.round(t.clientHeight*n)),i=this.meshes[this.object],s=st(this.orbit,i.box,r,o);return{width:r,height:o,camera:s,viewProj:et(ct(s),at(s)),model:Se(),irradiance:bt(this.effective),exposure:this.exposure,tonemap:ft[this.tonemap],envRotation:tt(xt(this.yaw,this.pitch)),showBackground:this.showBackground,clear:[.16,.17,.19]}}draw(){this.renderer.render(this.frame()),document.body.dataset.frames=String(Number(document.body.dataset.frames??0)+1)}}const zt={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_main + crates/sh9-render/src/shaders/sh9.wgsl:fs_main",blocks:[{name:"Uniforms_block_0Vertex",binding:0},{name:"Uniforms_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_1_fs",binding:1}],vertex:`#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
struct VsIn {
    vec3 position;
    vec3 normal;
    vec2 uv;
};
struct VsOut {
    vec4 clip;
    vec3 normal;
    vec2 uv;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Vertex { Uniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec2 _p2vs_location2;
smooth out vec3 _vs2fs_location0;
smooth out vec2 _vs2fs_location1;

void main() {
    VsIn v = VsIn(_p2vs_location0, _p2vs_location1, _p2vs_location2);
    VsOut out_ = VsOut(vec4(0.0), vec3(0.0), vec2(0.0));
    mat4x4 _e4 = _group_0_binding_0_vs.model;
    vec4 world = (_e4 * vec4(v.position, 1.0));
    mat4x4 _e12 = _group_0_binding_0_vs.view_proj;
    out_.clip = (_e12 * world);
    mat4x4 _e17 = _group_0_binding_0_vs.normal_matrix;
    out_.normal = (_e17 * vec4(v.normal, 0.0)).xyz;
    out_.uv = v.uv;
    VsOut _e25 = out_;
    gl_Position = _e25.clip;
    _vs2fs_location0 = _e25.normal;
    _vs2fs_location1 = _e25.uv;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,fragment:`#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
struct VsOut {
    vec4 clip;
    vec3 normal;
    vec2 uv;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Fragment { Uniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_1_fs;

smooth in vec3 _vs2fs_location0;
smooth in vec2 _vs2fs_location1;
layout(location = 0) out vec4 _fs2p_location0;

vec3 sh9_irradiance(mat4x4 m_r, mat4x4 m_g, mat4x4 m_b, vec3 n) {
    vec4 v = vec4(n, 1.0);
    return vec3(dot(v, (m_r * v)), dot(v, (m_g * v)), dot(v, (m_b * v)));
}

vec3 irradiance(vec3 n_1) {
    mat4x4 _e3 = _group_0_binding_0_fs.irr_r;
    mat4x4 _e6 = _group_0_binding_0_fs.irr_g;
    mat4x4 _e9 = _group_0_binding_0_fs.irr_b;
    vec3 _e10 = sh9_irradiance(_e3, _e6, _e9, n_1);
    return _e10;
}

vec3 tonemap(vec3 c, uint mode) {
    vec3 y = vec3(0.0);
    if ((mode == TONEMAP_NONE)) {
        return c;
    }
    vec3 x = clamp(c, vec3(0.0), vec3(1e18));
    if ((mode == TONEMAP_REINHARD)) {
        y = (x / (vec3(1.0) + x));
    } else {
        if ((mode == TONEMAP_ACES)) {
            y = ((x * ((2.51 * x) + vec3(0.03))) / ((x * ((2.43 * x) + vec3(0.59))) + vec3(0.14)));
        } else {
            y = x;
        }
    }
    vec3 _e34 = y;
    return clamp(_e34, vec3(0.0), vec3(1.0));
}

vec3 srgb_encode(vec3 c_1) {
    vec3 l = clamp(c_1, vec3(0.0), vec3(1.0));
    vec3 hi = ((1.055 * pow(l, vec3(0.41666666))) - vec3(0.055));
    vec3 lo = (12.92 * l);
    return mix(hi, lo, lessThanEqual(l, vec3(0.0031308)));
}

vec3 finish(vec3 radiance) {
    vec3 c_2 = vec3(0.0);
    float _e3 = _group_0_binding_0_fs.exposure;
    uint _e7 = _group_0_binding_0_fs.tonemap;
    vec3 _e8 = tonemap((radiance * _e3), _e7);
    c_2 = _e8;
    uint _e12 = _group_0_binding_0_fs.flags;
    if (((_e12 & FLAG_SRGB_IN_SHADER) != 0u)) {
        vec3 _e17 = c_2;
        vec3 _e18 = srgb_encode(_e17);
        c_2 = _e18;
    }
    vec3 _e19 = c_2;
    return _e19;
}

vec3 albedo(vec2 uv) {
    vec4 _e3 = texture(_group_0_binding_1_fs, vec2(uv));
    vec4 _e7 = _group_0_binding_0_fs.base_color;
    return (_e3.xyz * _e7.xyz);
}

vec3 shading_normal(vec3 n_interp, bool front_facing_1) {
    vec3 n_2 = vec3(0.0);
    n_2 = normalize(n_interp);
    uint _e6 = _group_0_binding_0_fs.flags;
    bool mirrored = ((_e6 & FLAG_MIRRORED) != 0u);
    if ((front_facing_1 == mirrored)) {
        vec3 _e12 = n_2;
        n_2 = -(_e12);
    }
    vec3 _e14 = n_2;
    return _e14;
}

void main() {
    VsOut in_ = VsOut(gl_FragCoord, _vs2fs_location0, _vs2fs_location1);
    bool front_facing = gl_FrontFacing;
    vec3 _e3 = albedo(in_.uv);
    vec3 _e5 = shading_normal(in_.normal, front_facing);
    vec3 _e6 = irradiance(_e5);
    vec3 e = max(_e6, vec3(0.0));
    vec3 _e14 = finish(((_e3 * e) / vec3(3.1415927)));
    _fs2p_location0 = vec4(_e14, 1.0);
    return;
}

`},$t={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_background + crates/sh9-render/src/shaders/sh9.wgsl:fs_background",blocks:[{name:"Uniforms_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_3_fs",binding:3}],vertex:`#version 300 es

precision highp float;
precision highp int;

const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;


void main() {
    uint i = uint(gl_VertexID);
    float x = ((float(((i << 1u) & 2u)) * 2.0) - 1.0);
    float y = ((float((i & 2u)) * 2.0) - 1.0);
    gl_Position = vec4(x, y, 1.0, 1.0);
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,fragment:`#version 300 es

precision highp float;
precision highp int;

struct Uniforms {
    mat4x4 view_proj;
    mat4x4 model;
    mat4x4 normal_matrix;
    mat4x4 irr_r;
    mat4x4 irr_g;
    mat4x4 irr_b;
    vec4 base_color;
    float exposure;
    uint tonemap;
    uint flags;
    uint _pad;
};
const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;

layout(std140) uniform Uniforms_block_0Fragment { Uniforms _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_3_fs;

layout(location = 0) out vec4 _fs2p_location0;

vec3 tonemap(vec3 c, uint mode) {
    vec3 y = vec3(0.0);
    if ((mode == TONEMAP_NONE)) {
        return c;
    }
    vec3 x = clamp(c, vec3(0.0), vec3(1e18));
    if ((mode == TONEMAP_REINHARD)) {
        y = (x / (vec3(1.0) + x));
    } else {
        if ((mode == TONEMAP_ACES)) {
            y = ((x * ((2.51 * x) + vec3(0.03))) / ((x * ((2.43 * x) + vec3(0.59))) + vec3(0.14)));
        } else {
            y = x;
        }
    }
    vec3 _e34 = y;
    return clamp(_e34, vec3(0.0), vec3(1.0));
}

vec3 srgb_encode(vec3 c_1) {
    vec3 l = clamp(c_1, vec3(0.0), vec3(1.0));
    vec3 hi = ((1.055 * pow(l, vec3(0.41666666))) - vec3(0.055));
    vec3 lo = (12.92 * l);
    return mix(hi, lo, lessThanEqual(l, vec3(0.0031308)));
}

vec3 finish(vec3 radiance) {
    vec3 c_2 = vec3(0.0);
    float _e3 = _group_0_binding_0_fs.exposure;
    uint _e7 = _group_0_binding_0_fs.tonemap;
    vec3 _e8 = tonemap((radiance * _e3), _e7);
    c_2 = _e8;
    uint _e12 = _group_0_binding_0_fs.flags;
    if (((_e12 & FLAG_SRGB_IN_SHADER) != 0u)) {
        vec3 _e17 = c_2;
        vec3 _e18 = srgb_encode(_e17);
        c_2 = _e18;
    }
    vec3 _e19 = c_2;
    return _e19;
}

void main() {
    vec4 p = gl_FragCoord;
    ivec2 texel = ivec2(floor(p.xy));
    vec4 _e6 = texelFetch(_group_0_binding_3_fs, texel, 0);
    vec3 radiance_1 = _e6.xyz;
    vec3 _e8 = finish(radiance_1);
    _fs2p_location0 = vec4(_e8, 1.0);
    return;
}

`},Wt={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_background + web/src/gpu/background.wgsl:fs_env",blocks:[{name:"Params_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_1_fs",binding:1}],vertex:`#version 300 es

precision highp float;
precision highp int;

const uint TONEMAP_LINEAR = 0u;
const uint TONEMAP_REINHARD = 1u;
const uint TONEMAP_ACES = 2u;
const uint TONEMAP_NONE = 3u;
const uint FLAG_MIRRORED = 1u;
const uint FLAG_SRGB_IN_SHADER = 2u;
const float PI = 3.1415927;


void main() {
    uint i = uint(gl_VertexID);
    float x = ((float(((i << 1u) & 2u)) * 2.0) - 1.0);
    float y = ((float((i & 2u)) * 2.0) - 1.0);
    gl_Position = vec4(x, y, 1.0, 1.0);
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

`,fragment:`#version 300 es

precision highp float;
precision highp int;

struct Params {
    vec4 right;
    vec4 up;
    vec4 forward;
    vec4 rt0_;
    vec4 rt1_;
    vec4 rt2_;
    vec4 view;
};
const float PI = 3.1415927;

layout(std140) uniform Params_block_0Fragment { Params _group_0_binding_0_fs; };

uniform highp sampler2D _group_0_binding_1_fs;

layout(location = 0) out vec4 _fs2p_location0;

vec3 texel(int x, int y, ivec2 size) {
    int xw = (((x % size.x) + size.x) % size.x);
    int yc = min(max(y, 0), (size.y - 1));
    vec4 _e17 = texelFetch(_group_0_binding_1_fs, ivec2(xw, yc), 0);
    return _e17.xyz;
}

vec3 env_radiance(vec2 pixel) {
    float _e7 = _group_0_binding_0_fs.view.x;
    float nx = (((2.0 * pixel.x) / _e7) - 1.0);
    float _e17 = _group_0_binding_0_fs.view.y;
    float ny = (1.0 - ((2.0 * pixel.y) / _e17));
    float t = _group_0_binding_0_fs.view.z;
    vec4 _e27 = _group_0_binding_0_fs.forward;
    vec4 _e31 = _group_0_binding_0_fs.right;
    float _e37 = _group_0_binding_0_fs.view.w;
    vec4 _e43 = _group_0_binding_0_fs.up;
    vec3 d = normalize(((_e27.xyz + (_e31.xyz * ((nx * t) * _e37))) + (_e43.xyz * (ny * t))));
    vec4 _e51 = _group_0_binding_0_fs.rt0_;
    vec4 _e56 = _group_0_binding_0_fs.rt1_;
    vec4 _e61 = _group_0_binding_0_fs.rt2_;
    vec3 l = normalize(vec3(dot(_e51.xyz, d), dot(_e56.xyz, d), dot(_e61.xyz, d)));
    ivec2 size_1 = ivec2(uvec2(textureSize(_group_0_binding_1_fs, 0).xy));
    float u = ((atan(l.x, l.z) / 6.2831855) + 0.5);
    float v = (acos(clamp(l.y, -1.0, 1.0)) / PI);
    float fx = ((u * float(size_1.x)) - 0.5);
    float fy = ((v * float(size_1.y)) - 0.5);
    int ix = int(floor(fx));
    int iy = int(floor(fy));
    float tx = (fx - floor(fx));
    float ty = (fy - floor(fy));
    vec3 _e101 = texel(ix, iy, size_1);
    vec3 _e104 = texel((ix + 1), iy, size_1);
    vec3 top = mix(_e101, _e104, tx);
    vec3 _e108 = texel(ix, (iy + 1), size_1);
    vec3 _e113 = texel((ix + 1), (iy + 1), size_1);
    vec3 bot = mix(_e108, _e113, tx);
    return mix(top, bot, ty);
}

void main() {
    vec4 pos = gl_FragCoord;
    vec3 _e2 = env_radiance(pos.xy);
    _fs2p_location0 = vec4(_e2, 1.0);
    return;
}

`},X=416,be=112;function ee(e,t,n){const r=new ArrayBuffer(X),o=new Float32Array(r),i=new Uint32Array(r);o.set(ae(e.viewProj),0),o.set(ae(e.model),16),o.set(ae(rt(e.model)),32);for(let s=0;s<3;s++)for(let a=0;a<16;a++)o[48+16*s+a]=e.irradiance[16*s+a];return o.set(t.slice(0,4),96),o[100]=e.exposure,i[101]=e.tonemap,i[102]=n,i[103]=0,r}function We(e){const t=ht(e.camera),n=nt(e.envRotation),r=new Float32Array(be/4);return r.set([...t.right,0,...t.up,0,...t.forward,0],0),r.set([...n[0],0,...n[1],0,...n[2],0],12),r.set([e.width,e.height,t.tanHalf,e.camera.aspect],24),r}function Vt(e){return e[0][0]*(e[1][1]*e[2][2]-e[1][2]*e[2][1])-e[0][1]*(e[1][0]*e[2][2]-e[1][2]*e[2][0])+e[0][2]*(e[1][0]*e[2][1]-e[1][1]*e[2][0])}function Ve(e){return pe|(Vt(e.model)<0?dt:0)}const jt=0,Ht=1,Xt=1,Me=3;function ue(e,t){const n=e.createProgram();for(const[r,o]of[[e.VERTEX_SHADER,t.vertex],[e.FRAGMENT_SHADER,t.fragment]]){const i=e.createShader(r);if(e.shaderSource(i,o),e.compileShader(i),!e.getShaderParameter(i,e.COMPILE_STATUS))throw new Error(`WebGL2 shader (${t.entryPoints}): ${e.getShaderInfoLog(i)}`);e.attachShader(n,i)}if(e.linkProgram(n),!e.getProgramParameter(n,e.LINK_STATUS))throw new Error(`WebGL2 program (${t.entryPoints}): ${e.getProgramInfoLog(n)}`);e.useProgram(n);for(const r of t.blocks){const o=e.getUniformBlockIndex(n,r.name);if(o===e.INVALID_INDEX)throw new Error(`WebGL2 program (${t.entryPoints}): no uniform block ${r.name}`);e.uniformBlockBinding(n,o,r.binding)}for(const r of t.samplers){const o=e.getUniformLocation(n,r.name);if(o===null)throw new Error(`WebGL2 program (${t.entryPoints}): no sampler ${r.name}`);e.uniform1i(o,r.binding)}return e.useProgram(null),n}class Fe{constructor(t){this.canvas=t;const n=t.getContext("webgl2",{antialias:!1,preserveDrawingBuffer:!0,alpha:!1});if(!n)throw new Error("this browser has neither WebGPU nor WebGL2");if(!n.getExtension("EXT_color_buffer_float"))throw new Error("WebGL2 without EXT_color_buffer_float (needed to draw the background)");this.gl=n;const r=n.getExtension("WEBGL_debug_renderer_info");this.description=String(r?n.getParameter(r.UNMASKED_RENDERER_WEBGL):n.getParameter(n.RENDERER)),this.surface=ue(n,zt),this.bgDraw=ue(n,$t),this.envLookup=ue(n,Wt),this.surfaceUbo=this.ubo(X),this.bgUbo=this.ubo(X),this.paramsUbo=this.ubo(be),this.env=n.createTexture(),this.white=this.rgba8(new Uint8Array([255,255,255,255]),1,1),this.emptyVao=n.createVertexArray(),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}canvas;kind="webgl2";description="";gl;surface;bgDraw;envLookup;env;white;parts=[];emptyVao;surfaceUbo;bgUbo;paramsUbo;targets=null;ubo(t){const n=this.gl,r=n.createBuffer();return n.bindBuffer(n.UNIFORM_BUFFER,r),n.bufferData(n.UNIFORM_BUFFER,t,n.DYNAMIC_DRAW),n.bindBuffer(n.UNIFORM_BUFFER,null),r}upload(t,n){const r=this.gl;r.bindBuffer(r.UNIFORM_BUFFER,t),r.bufferSubData(r.UNIFORM_BUFFER,0,n),r.bindBufferBase(r.UNIFORM_BUFFER,jt,t)}bindTexture(t,n){const r=this.gl;r.activeTexture(r.TEXTURE0+t),r.bindTexture(r.TEXTURE_2D,n)}rgba8(t,n,r){const o=this.gl,i=o.createTexture();return o.bindTexture(o.TEXTURE_2D,i),o.pixelStorei(o.UNPACK_COLORSPACE_CONVERSION_WEBGL,o.NONE),t instanceof Uint8Array?o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,n,r,0,o.RGBA,o.UNSIGNED_BYTE,t):o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,o.RGBA,o.UNSIGNED_BYTE,t),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MIN_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MAG_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_S,o.REPEAT),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_T,o.REPEAT),i}float32(t,n,r,o){const i=this.gl;i.bindTexture(i.TEXTURE_2D,t),i.pixelStorei(i.UNPACK_ALIGNMENT,4),i.texImage2D(i.TEXTURE_2D,0,i.RGBA32F,n,r,0,i.RGBA,i.FLOAT,o),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MIN_FILTER,i.NEAREST),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MAG_FILTER,i.NEAREST)}setEnvironment(t,n,r){this.float32(this.env,n,r,t)}setMesh(t){const n=this.gl;for(const r of this.parts)n.deleteVertexArray(r.vao),r.buffers.forEach(o=>n.deleteBuffer(o)),r.tex!==this.white&&n.deleteTexture(r.tex);this.parts=t.parts.map(r=>{const o=n.createVertexArray();n.bindVertexArray(o);const i=[];[[r.positions,3],[r.normals,3],[r.uvs,2]].forEach(([c,l],u)=>{const h=n.createBuffer();n.bindBuffer(n.ARRAY_BUFFER,h),n.bufferData(n.ARRAY_BUFFER,c,n.STATIC_DRAW),n.enableVertexAttribArray(u),n.vertexAttribPointer(u,l,n.FLOAT,!1,0,0),i.push(h)});const s=n.createBuffer();n.bindBuffer(n.ELEMENT_ARRAY_BUFFER,s),n.bufferData(n.ELEMENT_ARRAY_BUFFER,r.indices,n.STATIC_DRAW),i.push(s),n.bindVertexArray(null);const a=r.texture?this.rgba8(r.texture,r.texture.width,r.texture.height):this.white;return{vao:o,buffers:i,count:r.indices.length,tex:a,baseColor:r.baseColor}})}framebuffer(t,n){const r=this.gl,o=r.createFramebuffer();r.bindFramebuffer(r.FRAMEBUFFER,o),t(r);const i=r.checkFramebufferStatus(r.FRAMEBUFFER);if(i!==r.FRAMEBUFFER_COMPLETE)throw new Error(`WebGL2 ${n} framebuffer incomplete (0x${i.toString(16)})`);return o}renderbuffer(t,n,r){const o=this.gl,i=o.createRenderbuffer();return o.bindRenderbuffer(o.RENDERBUFFER,i),o.renderbufferStorage(o.RENDERBUFFER,t,n,r),i}ensureTargets(t,n){const r=this.targets;if(r&&r.width===t&&r.height===n)return r;const o=this.gl;r&&(o.deleteFramebuffer(r.frame),o.deleteFramebuffer(r.bg),o.deleteTexture(r.bgTex),r.renderbuffers.forEach(u=>o.deleteRenderbuffer(u)));const i=this.renderbuffer(o.RGBA8,t,n),s=this.renderbuffer(o.DEPTH_COMPONENT24,t,n),a=this.framebuffer(u=>{u.framebufferRenderbuffer(u.FRAMEBUFFER,u.COLOR_ATTACHMENT0,u.RENDERBUFFER,i),u.framebufferRenderbuffer(u.FRAMEBUFFER,u.DEPTH_ATTACHMENT,u.RENDERBUFFER,s)},"frame"),c=o.createTexture();this.float32(c,t,n,null);const l=this.framebuffer(u=>u.framebufferTexture2D(u.FRAMEBUFFER,u.COLOR_ATTACHMENT0,u.TEXTURE_2D,c,0),"background");return o.bindFramebuffer(o.FRAMEBUFFER,null),this.targets={width:t,height:n,frame:a,bgTex:c,bg:l,renderbuffers:[i,s]},this.targets}drawBackground(t,n){const r=this.gl;r.disable(r.DEPTH_TEST),r.bindVertexArray(this.emptyVao),r.bindFramebuffer(r.FRAMEBUFFER,n.bg),r.useProgram(this.envLookup),this.upload(this.paramsUbo,We(t)),this.bindTexture(Xt,this.env),r.drawArrays(r.TRIANGLES,0,3),r.bindFramebuffer(r.FRAMEBUFFER,n.frame),r.useProgram(this.bgDraw),this.upload(this.bgUbo,ee(t,[1,1,1,1],pe)),this.bindTexture(Me,n.bgTex),r.drawArrays(r.TRIANGLES,0,3),this.bindTexture(Me,null)}draw(t){const n=this.gl,{width:r,height:o}=t,i=this.ensureTargets(r,o);n.viewport(0,0,r,o),n.bindFramebuffer(n.FRAMEBUFFER,i.frame);const s=t.clear.map(c=>Math.min(Math.max(c,0),1));n.clearColor(s[0],s[1],s[2],1),n.clearDepth(1),n.clear(n.COLOR_BUFFER_BIT|n.DEPTH_BUFFER_BIT),n.disable(n.CULL_FACE),t.showBackground&&this.drawBackground(t,i),n.bindFramebuffer(n.FRAMEBUFFER,i.frame),n.enable(n.DEPTH_TEST),n.depthFunc(n.LESS),n.frontFace(n.CW),n.useProgram(this.surface);const a=Ve(t);for(const c of this.parts)this.upload(this.surfaceUbo,ee(t,c.baseColor,a)),this.bindTexture(Ht,c.tex),n.bindVertexArray(c.vao),n.drawElements(n.TRIANGLES,c.count,n.UNSIGNED_INT,0);return n.bindVertexArray(null),i}render(t){const{width:n,height:r}=t;(this.canvas.width!==n||this.canvas.height!==r)&&(this.canvas.width=n,this.canvas.height=r);const o=this.draw(t),i=this.gl;i.bindFramebuffer(i.READ_FRAMEBUFFER,o.frame),i.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),i.blitFramebuffer(0,0,n,r,0,r,n,0,i.COLOR_BUFFER_BIT,i.NEAREST),i.bindFramebuffer(i.FRAMEBUFFER,null)}async idle(){}async capture(t){this.render(t);const n=this.gl,{width:r,height:o}=t,i=new Uint8Array(4*r*o);return n.bindFramebuffer(n.FRAMEBUFFER,this.targets.frame),n.readPixels(0,0,r,o,n.RGBA,n.UNSIGNED_BYTE,i),n.bindFramebuffer(n.FRAMEBUFFER,null),{width:r,height:o,data:i}}}const qt=`// sh9.wgsl — irradiance environment maps as a quadratic form, per pixel.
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
`,Yt=`// background.wgsl — the environment seen through every pixel, for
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

// The environment's linear radiance through the pixel whose centre is
// \`pixel\` (in pixels from the top-left corner of the target).
fn env_radiance(pixel: vec2<f32>) -> vec3<f32> {
    let nx = 2.0 * pixel.x / p.view.x - 1.0;
    let ny = 1.0 - 2.0 * pixel.y / p.view.y;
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
    return mix(top, bot, ty);
}

// WebGPU: one invocation per pixel, into \`out_tex\`.
@compute @workgroup_size(8, 8)
fn cs_background(@builtin(global_invocation_id) id: vec3<u32>) {
    let w = u32(p.view.x);
    let h = u32(p.view.y);
    if (id.x >= w || id.y >= h) {
        return;
    }
    let pixel = vec2<f32>(f32(id.x) + 0.5, f32(id.y) + 0.5);
    textureStore(out_tex, vec2<i32>(i32(id.x), i32(id.y)), vec4<f32>(env_radiance(pixel), 1.0));
}

// WebGL2 (no compute shaders): the same lookup as a fragment shader, drawn
// with sh9.wgsl's vs_background into an rgba32float target the size of the
// canvas, which fs_background then reads as its background_tex. A
// fragment's position is its pixel centre, as \`pixel\` above.
@fragment
fn fs_env(@builtin(position) pos: vec4<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(env_radiance(pos.xy), 1.0);
}
`;class ve{constructor(t){this.canvas=t}canvas;kind="webgpu";description="";onLost;device;context=null;ctx2d=null;busy=!1;pending=null;format;surface;bgDraw;bgCompute;sampler;white;env=null;parts=[];bgUniforms;bgParams;bgTex=null;bgBinds=null;depth=null;static async create(t,n=!1){if(!("gpu"in navigator)||!navigator.gpu)throw new Error("this browser has no WebGPU (navigator.gpu is missing)");const r=await navigator.gpu.requestAdapter();if(!r)throw new Error("WebGPU is present but no adapter is available");const o=new ve(t);o.device=await r.requestDevice();const i=r.info;return o.description=[i?.vendor,i?.architecture,i?.description].filter(Boolean).join(" ")||"WebGPU adapter",o.device.lost.then(s=>o.onLost?.(`WebGPU device lost: ${s.message||s.reason}`)),o.device.addEventListener("uncapturederror",s=>o.onLost?.(`WebGPU error: ${s.error.message}`)),await o.init(n),o}async idle(){for(;this.busy;)await new Promise(t=>setTimeout(t,5))}async init(t){const n=this.device;if(t){if(this.format="rgba8unorm",this.ctx2d=this.canvas.getContext("2d"),!this.ctx2d)throw new Error("could not get a 2D canvas context for WebGPU readback");this.description+=" (readback display)"}else{const a=this.canvas.getContext("webgpu");if(!a)throw new Error("could not get a WebGPU canvas context");this.context=a,this.format=navigator.gpu.getPreferredCanvasFormat(),a.configure({device:n,format:this.format,alphaMode:"opaque"})}n.pushErrorScope("validation");const r=n.createShaderModule({code:qt,label:"sh9.wgsl"}),o=n.createShaderModule({code:Yt,label:"background.wgsl"}),i=(a,c)=>({arrayStride:4*c,attributes:[{shaderLocation:a,offset:0,format:c===3?"float32x3":"float32x2"}]});this.surface=n.createRenderPipeline({label:"surface",layout:"auto",vertex:{module:r,entryPoint:"vs_main",buffers:[i(0,3),i(1,3),i(2,2)]},fragment:{module:r,entryPoint:"fs_main",targets:[{format:this.format}]},primitive:{topology:"triangle-list",cullMode:"none",frontFace:"ccw"},depthStencil:{format:"depth24plus",depthWriteEnabled:!0,depthCompare:"less"}}),this.bgDraw=n.createRenderPipeline({label:"background",layout:"auto",vertex:{module:r,entryPoint:"vs_background"},fragment:{module:r,entryPoint:"fs_background",targets:[{format:this.format}]},primitive:{topology:"triangle-list"},depthStencil:{format:"depth24plus",depthWriteEnabled:!1,depthCompare:"always"}}),this.bgCompute=n.createComputePipeline({label:"background lookup",layout:"auto",compute:{module:o,entryPoint:"cs_background"}});const s=await n.popErrorScope();if(s)throw new Error(`WebGPU pipeline creation failed: ${s.message}`);this.sampler=n.createSampler({magFilter:"linear",minFilter:"linear",addressModeU:"repeat",addressModeV:"repeat"}),this.white=this.rgba8Texture(new Uint8Array([255,255,255,255]),1,1),this.bgUniforms=n.createBuffer({size:X,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.bgParams=n.createBuffer({size:be,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}rgba8Texture(t,n,r){const o=this.device.createTexture({size:[n,r],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST});return this.device.queue.writeTexture({texture:o},t,{bytesPerRow:4*n},[n,r]),o}setEnvironment(t,n,r){this.env?.destroy(),this.env=this.device.createTexture({size:[n,r],format:"rgba32float",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST}),this.device.queue.writeTexture({texture:this.env},t,{bytesPerRow:16*n},[n,r]),this.bgBinds=null}setMesh(t){for(const o of this.parts)[o.pos,o.nrm,o.uv,o.idx,o.uniforms].forEach(i=>i.destroy());const n=this.device,r=(o,i)=>{const s=n.createBuffer({size:Math.max(4,Math.ceil(o.byteLength/4)*4),usage:i|GPUBufferUsage.COPY_DST});return n.queue.writeBuffer(s,0,o),s};this.parts=t.parts.map(o=>{const i=n.createBuffer({size:X,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST});let s=this.white;o.texture&&(s=n.createTexture({size:[o.texture.width,o.texture.height],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST|GPUTextureUsage.RENDER_ATTACHMENT}),n.queue.copyExternalImageToTexture({source:o.texture},{texture:s},[o.texture.width,o.texture.height]));const a=n.createBindGroup({layout:this.surface.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:i}},{binding:1,resource:s.createView()},{binding:2,resource:this.sampler}]});return{pos:r(o.positions,GPUBufferUsage.VERTEX),nrm:r(o.normals,GPUBufferUsage.VERTEX),uv:r(o.uvs,GPUBufferUsage.VERTEX),idx:r(o.indices,GPUBufferUsage.INDEX),count:o.indices.length,uniforms:i,bind:a,baseColor:o.baseColor}})}ensureTargets(t,n){if(this.depth&&this.depth.width===t&&this.depth.height===n&&this.bgBinds)return;const r=this.device;(!this.depth||this.depth.width!==t||this.depth.height!==n)&&(this.depth?.destroy(),this.bgTex?.destroy(),this.depth=r.createTexture({size:[t,n],format:"depth24plus",usage:GPUTextureUsage.RENDER_ATTACHMENT}),this.bgTex=r.createTexture({size:[t,n],format:"rgba32float",usage:GPUTextureUsage.STORAGE_BINDING|GPUTextureUsage.TEXTURE_BINDING})),this.bgBinds={draw:r.createBindGroup({layout:this.bgDraw.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgUniforms}},{binding:3,resource:this.bgTex.createView()}]}),compute:r.createBindGroup({layout:this.bgCompute.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgParams}},{binding:1,resource:this.env.createView()},{binding:2,resource:this.bgTex.createView()}]})}}render(t){if(this.context){this.draw(t,this.context.getCurrentTexture().createView());return}this.pending=t,!this.busy&&(this.busy=!0,(async()=>{for(;this.pending;){const n=this.pending;this.pending=null;try{const r=await this.capture(n);this.ctx2d.putImageData(new ImageData(new Uint8ClampedArray(r.data),r.width,r.height),0,0)}catch(r){this.onLost?.(`WebGPU readback failed: ${r instanceof Error?r.message:r}`)}}this.busy=!1})())}async capture(t){const n=this.device,{width:r,height:o}=t,i=n.createTexture({size:[r,o],format:this.format,usage:GPUTextureUsage.RENDER_ATTACHMENT|GPUTextureUsage.COPY_SRC});this.draw(t,i.createView());const s=Math.ceil(4*r/256)*256,a=n.createBuffer({size:s*o,usage:GPUBufferUsage.COPY_DST|GPUBufferUsage.MAP_READ}),c=n.createCommandEncoder();c.copyTextureToBuffer({texture:i},{buffer:a,bytesPerRow:s},[r,o]),n.queue.submit([c.finish()]),await a.mapAsync(GPUMapMode.READ);const l=new Uint8Array(a.getMappedRange()),u=new Uint8Array(4*r*o),h=this.format.startsWith("bgra");for(let _=0;_<o;_++)for(let g=0;g<r;g++){const m=_*s+4*g,p=4*(_*r+g);u[p]=l[m+(h?2:0)],u[p+1]=l[m+1],u[p+2]=l[m+(h?0:2)],u[p+3]=l[m+3]}return a.unmap(),a.destroy(),i.destroy(),{width:r,height:o,data:u}}draw(t,n){const{width:r,height:o}=t;(this.canvas.width!==r||this.canvas.height!==o)&&(this.canvas.width=r,this.canvas.height=o),this.ensureTargets(r,o);const i=this.device,s=Ve(t);for(const u of this.parts)i.queue.writeBuffer(u.uniforms,0,ee(t,u.baseColor,s));i.queue.writeBuffer(this.bgUniforms,0,ee(t,[1,1,1,1],pe)),i.queue.writeBuffer(this.bgParams,0,We(t));const a=i.createCommandEncoder();if(t.showBackground){const u=a.beginComputePass();u.setPipeline(this.bgCompute),u.setBindGroup(0,this.bgBinds.compute),u.dispatchWorkgroups(Math.ceil(r/8),Math.ceil(o/8)),u.end()}const c=t.clear.map(u=>Math.min(Math.max(u,0),1)),l=a.beginRenderPass({colorAttachments:[{view:n,loadOp:"clear",storeOp:"store",clearValue:{r:c[0],g:c[1],b:c[2],a:1}}],depthStencilAttachment:{view:this.depth.createView(),depthLoadOp:"clear",depthClearValue:1,depthStoreOp:"discard"}});t.showBackground&&(l.setPipeline(this.bgDraw),l.setBindGroup(0,this.bgBinds.draw),l.draw(3)),l.setPipeline(this.surface);for(const u of this.parts)l.setBindGroup(0,u.bind),l.setVertexBuffer(0,u.pos),l.setVertexBuffer(1,u.nrm),l.setVertexBuffer(2,u.uv),l.setIndexBuffer(u.idx,"uint32"),l.drawIndexed(u.count);l.end(),i.queue.submit([a.finish()])}}function Kt(e){const t=new URLSearchParams(e).get("backend");return t==="webgpu"||t==="webgl2"?t:"auto"}function Jt(e){return new URLSearchParams(e).get("present")==="readback"}async function Qt(e,t,n=!1){if(t==="webgl2")return{renderer:new Fe(e),note:""};try{return{renderer:await ve.create(e,n),note:""}}catch(r){if(t==="webgpu")throw new Error(`WebGPU was asked for (?backend=webgpu) but is not usable: ${r instanceof Error?r.message:r}`);const o=e.cloneNode(!1);return e.replaceWith(o),{renderer:new Fe(o),note:`WebGPU unavailable (${r instanceof Error?r.message:r}); using WebGL2`}}}function Zt(e){const t=[1/0,1/0,1/0],n=[-1/0,-1/0,-1/0];for(const r of e)for(let o=0;o<r.positions.length;o+=3)for(let i=0;i<3;i++)t[i]=Math.min(t[i],r.positions[o+i]),n[i]=Math.max(n[i],r.positions[o+i]);return t[0]<=n[0]?{min:t,max:n}:{min:[-1,-1,-1],max:[1,1,1]}}const en=1179937895,tn=1313821514,nn=5130562,rn={SCALAR:1,VEC2:2,VEC3:3,VEC4:4,MAT4:16},on={5120:1,5121:1,5122:2,5123:2,5125:4,5126:4};function sn(e,t){const n=new DataView(e.buffer,e.byteOffset,e.byteLength);if(e.length>=12&&n.getUint32(0,!0)===en){const s=n.getUint32(4,!0);if(s!==2)throw new Error(`${t}: glTF binary version ${s}, only version 2 is read`);const a=Math.min(n.getUint32(8,!0),e.length);let c=12,l=null,u=null;for(;c+8<=a;){const _=n.getUint32(c,!0),g=n.getUint32(c+4,!0),m=c+8;if(m+_>a)throw new Error(`${t}: GLB chunk runs past the end of the file`);const p=e.subarray(m,m+_);g===tn&&!l?l=Pe(new TextDecoder().decode(p),t):g===nn&&!u&&(u=p),c=m+_+(4-_%4)%4}if(!l)throw new Error(`${t}: GLB file has no JSON chunk`);const h=(l.buffers??[]).map((_,g)=>{if(_.uri===void 0){if(!u)throw new Error(`${t}: buffer ${g} refers to a BIN chunk the file does not have`);return u}return he(_.uri,t,g)});return{json:l,buffers:h}}const r=new TextDecoder().decode(e);if(!r.trimStart().startsWith("{"))throw new Error(`${t}: neither a GLB file nor glTF JSON`);const o=Pe(r,t),i=(o.buffers??[]).map((s,a)=>he(s.uri,t,a));return{json:o,buffers:i}}function Pe(e,t){try{const n=JSON.parse(e);if(typeof n!="object"||n===null)throw new Error("not an object");return n}catch(n){throw new Error(`${t}: glTF JSON does not parse (${n.message})`)}}function he(e,t,n){if(typeof e!="string")throw new Error(`${t}: buffer ${n} has no data`);const r=/^data:[^;,]*;base64,(.*)$/s.exec(e);if(!r)throw new Error(`${t}: buffer ${n} is the external file '${e}'; drop a .glb (everything in one file) instead`);const o=atob(r[1]),i=new Uint8Array(o.length);for(let s=0;s<o.length;s++)i[s]=o.charCodeAt(s);return i}function Y(e,t,n,r){const o=e.json.accessors?.[t];if(!o)throw new Error(`${n}: accessor ${t} does not exist`);const i=rn[o.type],s=on[o.componentType];if(!i||!s)throw new Error(`${n}: accessor ${t} has an unknown type ${o.type}/${o.componentType}`);if(r!==void 0&&i!==r)throw new Error(`${n}: accessor ${t} is ${o.type}, expected ${r} components`);const a=o.count,c=new Float64Array(a*i);if(o.bufferView===void 0)return{data:c,count:a,comps:i};if(o.sparse)throw new Error(`${n}: sparse accessors are not supported`);const l=e.json.bufferViews?.[o.bufferView];if(!l)throw new Error(`${n}: bufferView ${o.bufferView} does not exist`);const u=e.buffers[l.buffer];if(!u)throw new Error(`${n}: buffer ${l.buffer} does not exist`);const h=l.byteStride??i*s,_=(l.byteOffset??0)+(o.byteOffset??0),g=_+(a-1)*h+i*s;if(a>0&&(g>u.length||g>(l.byteOffset??0)+l.byteLength))throw new Error(`${n}: accessor ${t} reads past the end of its buffer`);const m=new DataView(u.buffer,u.byteOffset,u.byteLength),p=o.normalized===!0;for(let v=0;v<a;v++)for(let E=0;E<i;E++){const b=_+v*h+E*s;let x;switch(o.componentType){case 5126:x=m.getFloat32(b,!0);break;case 5125:x=m.getUint32(b,!0);break;case 5123:x=m.getUint16(b,!0),p&&(x/=65535);break;case 5122:x=m.getInt16(b,!0),p&&(x=Math.max(x/32767,-1));break;case 5121:x=m.getUint8(b),p&&(x/=255);break;default:x=m.getInt8(b),p&&(x=Math.max(x/127,-1));break}c[v*i+E]=x}return{data:c,count:a,comps:i}}const an=[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1];function cn(e,t){const n=new Array(16).fill(0);for(let r=0;r<4;r++)for(let o=0;o<4;o++)for(let i=0;i<4;i++)n[4*r+o]+=e[4*i+o]*t[4*r+i];return n}function un(e){if(Array.isArray(e.matrix)&&e.matrix.length===16)return e.matrix.map(Number);const[t,n,r]=e.translation??[0,0,0],[o,i,s,a]=e.rotation??[0,0,0,1],[c,l,u]=e.scale??[1,1,1],h=[1-2*(i*i+s*s),2*(o*i+s*a),2*(o*s-i*a),2*(o*i-s*a),1-2*(o*o+s*s),2*(i*s+o*a),2*(o*s+i*a),2*(i*s-o*a),1-2*(o*o+i*i)];return[h[0]*c,h[1]*c,h[2]*c,0,h[3]*l,h[4]*l,h[5]*l,0,h[6]*u,h[7]*u,h[8]*u,0,t,n,r,1]}function ln(e,t){const n=sn(e,t),r=n.json,o=[],i=(c,l,u)=>{const h=r.nodes?.[c];if(!h||u>64)return;const _=cn(l,un(h));if(h.mesh!==void 0){const g=r.meshes?.[h.mesh];if(!g)throw new Error(`${t}: node ${c} refers to a missing mesh`);for(const m of g.primitives??[]){const p=fn(n,m,_,t);p&&o.push(p)}}for(const g of h.children??[])i(g,_,u+1)},a=r.scenes?.[r.scene??0]?.nodes??(r.nodes??[]).map((c,l)=>l);for(const c of a)i(c,an,0);if(o.length===0)throw new Error(`${t}: no triangle meshes found`);return{parts:o,doc:n}}function fn(e,t,n,r){if((t.mode??4)!==4)return null;const i=t.attributes??{};if(i.POSITION===void 0)return null;const s=Y(e,i.POSITION,r,3),a=s.count;let c;if(t.indices!==void 0){const b=Y(e,t.indices,r,1);c=Uint32Array.from(b.data);for(const x of c)if(x>=a)throw new Error(`${r}: index ${x} is past the ${a} vertices`)}else c=Uint32Array.from({length:a-a%3},(b,x)=>x);const l=new Float32Array(3*a);for(let b=0;b<a;b++){const x=s.data[3*b],U=s.data[3*b+1],oe=s.data[3*b+2];for(let M=0;M<3;M++)l[3*b+M]=n[M]*x+n[4+M]*U+n[8+M]*oe+n[12+M]}let u;if(i.NORMAL!==void 0){const b=Y(e,i.NORMAL,r,3),x=hn(n);u=new Float32Array(3*a);for(let U=0;U<a;U++){const oe=b.data[3*U],M=b.data[3*U+1],Je=b.data[3*U+2],O=[0,1,2].map(se=>x[se][0]*oe+x[se][1]*M+x[se][2]*Je),ie=Math.hypot(O[0],O[1],O[2])||1;u.set([O[0]/ie,O[1]/ie,O[2]/ie],3*U)}}else u=_n(l,c);if(dn(n)<0)for(let b=0;b+2<c.length;b+=3)[c[b+1],c[b+2]]=[c[b+2],c[b+1]];const h=new Float32Array(2*a);if(i.TEXCOORD_0!==void 0){const b=Y(e,i.TEXCOORD_0,r,2);h.set(b.data)}const g=(t.material!==void 0?e.json.materials?.[t.material]:void 0)?.pbrMetallicRoughness??{},m=g.baseColorFactor??[1,1,1,1],p=[m[0],m[1],m[2],m[3]].map(Number);let v;const E=g.baseColorTexture?.index;return E!==void 0&&i.TEXCOORD_0!==void 0&&(v=e.json.textures?.[E]?.source),{positions:l,normals:u,uvs:h,indices:c,baseColor:p,image:v}}function dn(e){return e[0]*(e[5]*e[10]-e[9]*e[6])-e[4]*(e[1]*e[10]-e[9]*e[2])+e[8]*(e[1]*e[6]-e[5]*e[2])}function hn(e){const t=[[e[0],e[4],e[8]],[e[1],e[5],e[9]],[e[2],e[6],e[10]]],n=(r,o)=>{const i=[0,1,2].filter(c=>c!==r),s=[0,1,2].filter(c=>c!==o),a=t[i[0]][s[0]]*t[i[1]][s[1]]-t[i[0]][s[1]]*t[i[1]][s[0]];return(r+o)%2?-a:a};return[0,1,2].map(r=>[0,1,2].map(o=>n(r,o)))}function _n(e,t){const n=new Float32Array(e.length);for(let r=0;r+2<t.length;r+=3){const[o,i,s]=[t[r],t[r+1],t[r+2]],a=[0,1,2].map(u=>e[3*i+u]-e[3*o+u]),c=[0,1,2].map(u=>e[3*s+u]-e[3*o+u]),l=[a[1]*c[2]-a[2]*c[1],a[2]*c[0]-a[0]*c[2],a[0]*c[1]-a[1]*c[0]];for(const u of[o,i,s])for(let h=0;h<3;h++)n[3*u+h]+=l[h]}for(let r=0;r<n.length;r+=3){const o=Math.hypot(n[r],n[r+1],n[r+2])||1;n[r]/=o,n[r+1]/=o,n[r+2]/=o}return n}function gn(e,t){const n=e.json.images?.[t];if(!n)return null;if(n.bufferView!==void 0){const r=e.json.bufferViews?.[n.bufferView],o=r&&e.buffers[r.buffer];if(!o)return null;const i=r.byteOffset??0;return{bytes:o.subarray(i,i+r.byteLength),mime:n.mimeType??"image/png"}}if(typeof n.uri=="string"&&n.uri.startsWith("data:")){const r=/^data:([^;,]*)/.exec(n.uri)?.[1]||"image/png";return{bytes:he(n.uri,"image",t),mime:r}}return null}async function mn(e,t){const{parts:n,doc:r}=ln(e,t),o=new Map;for(const i of n)if(i.image!==void 0){if(!o.has(i.image)){const s=gn(r,i.image);let a=null;if(s&&typeof createImageBitmap=="function")try{a=await createImageBitmap(new Blob([s.bytes],{type:s.mime}),{colorSpaceConversion:"none",premultiplyAlpha:"none"})}catch{a=null}o.set(i.image,a)}i.texture=o.get(i.image)??null}return{name:t,parts:n,box:Zt(n)}}function pn(e){return!Number.isFinite(e)||e===0?"0":String(Number(e.toPrecision(7)))}function _e(e,t=3){return Number.isFinite(e)?String(Number(e.toPrecision(t))):String(e)}function te(e){return`${(100*e).toFixed(e<.01?2:1)}%`}const Ue=["red","green","blue"],we=(e,t,n)=>.2126*e+.7152*t+.0722*n;class bn{constructor(t,n,r){this.table=t,this.hooks=r;const o=t.tBodies[0];n.forEach((i,s)=>{const a=document.createElement("tr"),c=document.createElement("th");c.scope="row",c.textContent=i,a.appendChild(c);const l=[],u=[];for(let g=0;g<3;g++){const m=document.createElement("td");m.className=`ch ch${g}`;const p=document.createElement("input");p.type="range",p.setAttribute("aria-label",`${i} ${Ue[g]} slider`),p.dataset.i=String(s),p.dataset.ch=String(g);const v=document.createElement("input");v.type="number",v.step="any",v.className="coeff",v.setAttribute("aria-label",`${i} ${Ue[g]} value`),v.dataset.i=String(s),v.dataset.ch=String(g),p.addEventListener("input",()=>this.edit(s,g,Number(p.value))),v.addEventListener("change",()=>{const E=Number(v.value);if(v.value.trim()===""||!Number.isFinite(E)){v.setCustomValidity("enter a number"),v.reportValidity();return}v.setCustomValidity(""),this.edit(s,g,E)}),m.append(v,p),a.appendChild(m),l.push(p),u.push(v)}const h=document.createElement("td"),_=document.createElement("button");_.type="button",_.textContent="only",_.className="only",_.setAttribute("aria-pressed","false"),_.setAttribute("aria-label",`${i} only: set every other coefficient to zero`),_.addEventListener("click",()=>r.onOnly(s)),h.appendChild(_),a.appendChild(h),o.appendChild(a),this.sliders.push(l),this.numbers.push(u),this.only.push(_)})}table;hooks;sliders=[];numbers=[];only=[];range=1;mode="rgb";edit(t,n,r){this.hooks.onEdit(t,this.mode==="grey"?-1:n,r)}setMode(t){this.mode=t,this.table.classList.toggle("grey",t==="grey"),this.table.tHead.rows[0].cells[1].textContent=t==="grey"?"grey":"R"}setRange(t){this.range=t>0&&Number.isFinite(t)?t:1;for(const n of this.sliders)for(const r of n)r.min=String(-this.range),r.max=String(this.range),r.step=String(this.range/1e3)}show(t){for(let n=0;n<9;n++)for(let r=0;r<3;r++){const o=this.mode==="grey"?we(t[3*n],t[3*n+1],t[3*n+2]):t[3*n+r],i=this.numbers[n][r];document.activeElement!==i&&(i.value=pn(o)),i.dataset.value=String(o),this.sliders[n][r].value=String(o)}}setOnly(t){this.only.forEach((n,r)=>n.setAttribute("aria-pressed",String(r===t)))}}class vn{constructor(t,n){this.formats=t,this.text=n,this.current=t[0].id;const r=document.getElementById("export-tabs");t.forEach((o,i)=>{const s=document.createElement("button");s.type="button",s.role="tab",s.id=`export-${o.id}`,s.textContent=o.label,s.addEventListener("click",()=>this.select(o.id)),s.addEventListener("keydown",l=>{const u=l.key==="ArrowRight"?1:l.key==="ArrowLeft"?-1:0;if(!u)return;const h=t[(i+u+t.length)%t.length].id;this.select(h),this.tabs.get(h).focus()});const a=document.createElement("button");a.type="button",a.className="copy-one",a.id=`copy-${o.id}`,a.textContent="copy",a.title=`Copy the ${o.label} export`,a.setAttribute("aria-label",`Copy the ${o.label} export`),a.addEventListener("click",()=>{this.copy(o.id)});const c=document.createElement("span");c.className="tab-group",c.append(s,a),r.appendChild(c),this.tabs.set(o.id,s)}),document.getElementById("copy").addEventListener("click",()=>{this.copy(this.current)}),this.select(this.current)}formats;text;current;tabs=new Map;select(t){this.current=t;for(const[n,r]of this.tabs)r.setAttribute("aria-selected",String(n===t)),r.tabIndex=n===t?0:-1;this.refresh()}refresh(){const t=document.getElementById("export-text");let n;try{n=this.text(this.current)}catch(r){n=`export failed: ${r instanceof Error?r.message:String(r)}`}t.value=n}async copy(t){t!==this.current&&this.select(t);const n=document.getElementById("export-text"),r=document.getElementById("copy-status"),o=this.formats.find(i=>i.id===t)?.label??t;try{await navigator.clipboard.writeText(n.value),r.textContent=`${o} copied`}catch{n.select();const i=document.execCommand("copy");r.textContent=i?`${o} copied`:"copy failed: select the text and press Ctrl+C"}}}function le(e,t){document.getElementById(e).getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(t),fe,de),0,0)}function wn(e,t,n,r,o){if(le("irr-sh",Ae(e,n/Math.PI,r)),t){le("irr-exact",Ae(t,n/Math.PI,r));let i=0;for(const s of t)i=Math.max(i,s);le("irr-err",gt(e,t,o*i))}}const je=()=>document.getElementById("error"),xn=()=>document.getElementById("messages");function q(e){const t=je();t.textContent=e,t.hidden=!1}function He(){const e=je();e.textContent="",e.hidden=!0}function yn(e){xn().replaceChildren(...e.map(n=>{const r=document.createElement("p");return r.className="warning",r.textContent=`warning: ${n}`,r}))}function Xe(e){return e instanceof Error?e.message:String(e)}function En(e,t,n){const r=new Map;let o=0;const i=()=>t.pitchDeg=Math.max(-89,Math.min(89,t.pitchDeg)),s=()=>t.zoom=Math.max(.3,Math.min(5,t.zoom));e.addEventListener("pointerdown",c=>{e.setPointerCapture(c.pointerId),r.set(c.pointerId,{x:c.clientX,y:c.clientY})}),e.addEventListener("pointermove",c=>{const l=r.get(c.pointerId);if(l){if(r.size===2){const[u,h]=[...r.values()],_=Math.hypot(u.x-h.x,u.y-h.y);r.set(c.pointerId,{x:c.clientX,y:c.clientY});const[g,m]=[...r.values()],p=Math.hypot(g.x-m.x,g.y-m.y);o&&_>0&&(t.zoom*=_/p),o=p,s()}else t.yawDeg-=(c.clientX-l.x)*.4,t.pitchDeg+=(c.clientY-l.y)*.4,i(),r.set(c.pointerId,{x:c.clientX,y:c.clientY});n()}});const a=c=>{r.delete(c.pointerId),o=0};e.addEventListener("pointerup",a),e.addEventListener("pointercancel",a),e.addEventListener("wheel",c=>{c.preventDefault(),t.zoom*=Math.exp(c.deltaY*.001),s(),n()},{passive:!1}),e.addEventListener("keydown",c=>{const l=c.shiftKey?15:5;switch(c.key){case"ArrowLeft":t.yawDeg-=l;break;case"ArrowRight":t.yawDeg+=l;break;case"ArrowUp":t.pitchDeg+=l;break;case"ArrowDown":t.pitchDeg-=l;break;case"+":case"=":t.zoom/=1.1;break;case"-":case"_":t.zoom*=1.1;break;case"0":Object.assign(t,Le());break;default:return}c.preventDefault(),i(),s(),n()})}const Rn=["R","G","B"];class An{constructor(t,n,r){this.set=t,this.get=n,this.rotation=r;const o=document.getElementById("window-panel");o.innerHTML=`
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
      </fieldset>`,this.note=document.getElementById("win-note"),this.family=document.getElementById("win-family"),this.cutoff=document.getElementById("win-cutoff"),document.getElementById("win-apply").addEventListener("click",()=>this.apply()),document.getElementById("win-auto").addEventListener("click",()=>this.auto())}set;get;rotation;warn=document.getElementById("ringing");note;family;cutoff;report(t,n,r){const o=Tt(t,n);this.note.textContent=`${r}: irradiance energy ${te(o[0])}, largest change ${te(o[2])} of the peak E`}apply(){const t=Number(this.cutoff.value);if(!(t>0)){this.note.textContent="the cutoff must be a positive number of bands";return}const n=this.get(),r=Rt(n,this.family.value,t);this.set(Float64Array.from(r)),this.report(n,r,`${this.family.value} window, cutoff ${t}`)}auto(){const t=this.get();try{const n=At(t,this.family.value),r=n[0];if(Number.isNaN(r)){this.note.textContent="E(n) is already >= 0 everywhere: no window needed";return}const o=Float64Array.from(n.subarray(1,28));this.cutoff.value=String(Number(r.toPrecision(4))),this.set(o),this.report(t,o,`${this.family.value} window, cutoff ${_e(r,4)} (mildest with E >= 0)`)}catch(n){this.note.textContent=n instanceof Error?n.message:String(n)}}update(t){const n=vt(t),r=[0,1,2].filter(s=>n[4*s]<0);if(document.body.dataset.minIrradiance=String(Math.min(n[0],n[4],n[8])),r.length===0){this.warn.hidden=!0;return}const o=r.map(s=>`${Rn[s]} ${_e(n[4*s],4)} toward (${[1,2,3].map(a=>n[4*s+a].toFixed(2)).join(", ")})`);this.warn.hidden=!1;const i=this.rotation();this.warn.textContent=`The minimum irradiance is negative: ${o.join("; ")}${i.yaw||i.pitch?" (rotated frame)":""}. Nine coefficients ring below zero opposite a bright, small light; a window (below) trades a little sharpness for E ≥ 0.`}}const Tn=[{id:"threejs",label:"three.js"},{id:"babylon",label:"Babylon.js"},{id:"gltf",label:"glTF"},{id:"json",label:"JSON"},{id:"glsl",label:"GLSL"},{id:"wgsl",label:"WGSL"}],y=e=>document.getElementById(e),d=new kt;let F,qe,Ye,V,ne=1,S=0,ge=0,A=null,Ne=0;const me=new Map;function Mn(e,t,n,r,o){return new Promise(i=>{const s=ne++;me.set(s,i),re({type:"bench",id:s,bytes:e,name:t,width:n,height:r,runs:o},[e])})}function L(e){y("busy").hidden=!e,document.body.dataset.state=e?"loading":"ready"}function re(e,t=[]){V.postMessage(e,t)}function Ke(){V=new Worker(new URL(""+new URL("worker-B69TuJ4z.js",import.meta.url).href,import.meta.url),{type:"module"}),V.onmessage=e=>Fn(e.data),V.onerror=e=>{q(`worker failed: ${e.message}`),L(!1)}}function Fn(e){switch(e.type){case"loaded":{if(e.id!==S)return;d.info=e.info,d.original=e.coeffs,d.coeffs=Float64Array.from(e.coeffs),d.exact=e.exact,d.exactFor={yaw:d.yaw,pitch:d.pitch},A=null,F.setOnly(null),d.renderer.setEnvironment(e.background,2*Re,Re),Pn();const t=Math.max(Math.abs(e.coeffs[0]),Math.abs(e.coeffs[1]),Math.abs(e.coeffs[2]));F.setRange(1.5*t),yn(e.info.warnings),He();const n=e.info;y("map-info").textContent=`${n.name}: ${n.format}, ${n.width}x${n.height} ${n.layout}; projected in ${n.projectMs.toFixed(1)} ms (wasm, one thread); solid angle sum ${n.solidAngleSum.toFixed(6)} (4π = 12.566371)`,document.body.dataset.map=n.name,R(),L(!1);break}case"exact":if(e.id!==ge)return;d.exact=e.exact,d.exactFor={yaw:e.yaw,pitch:e.pitch},R();break;case"error":{e.id===S&&L(!1),q(e.message),/unreachable|RuntimeError/.test(e.message)&&(V.terminate(),Ke());break}case"bench":me.get(e.id)?.(e),me.delete(e.id);break}}function Pn(){const e=d.original,t=we(e[0],e[1],e[2])/(2*Math.sqrt(Math.PI)),n=t>0?Math.round(10*Math.log2(.5/t))/10:0;d.exposureStops=Math.max(-10,Math.min(10,n)),y("exposure").value=String(d.exposureStops),y("exposure-out").textContent=d.exposureStops.toFixed(1)}function R(){d.lightingChanged(),F.show(d.coeffs);const e={linear:0,reinhard:1,aces:2}[d.tonemap],t=d.exactFor.yaw===d.yaw&&d.exactFor.pitch===d.pitch;wn(d.shMap,d.exact,d.exposure,e,.1);const n=d.stats;y("irr-stats").textContent=d.exact?`nine-term vs exact: mean |ΔE| = ${te(n.mean)}, max = ${te(n.max)} of the total intensity Φ (as sh9 compare)${t?"":" (exact map updating…)"}`:"",Ye.update(d.effective),qe.refresh(),document.body.dataset.revision=String(Number(document.body.dataset.revision??0)+1)}function Un(){clearTimeout(Ne),Ne=window.setTimeout(()=>{ge=ne++,re({type:"exact",id:ge,yaw:d.yaw,pitch:d.pitch})},120)}async function Ie(e){const t=e.name;try{const n=await e.arrayBuffer();if(/\.(glb|gltf)$/i.test(t)){const r=await mn(new Uint8Array(n),t);d.meshes.mesh=r;const o=y("object").querySelector("option[value=mesh]");o.disabled=!1,o.textContent=`mesh: ${t}`,y("object").value="mesh",d.setObject("mesh"),He();return}xe(n,t)}catch(n){q(Xe(n))}}let Q=null;function xe(e,t){Q={bytes:e.slice(0),name:t},L(!0),S=ne++;const n=y("layout").value||void 0,r=y("sanitize").checked,o=Number(y("max-pixels").value),i=Number.isFinite(o)&&o>=1?o:void 0;re({type:"load",id:S,bytes:e,name:t,layout:n,sanitize:r,maxPixels:i,yaw:d.yaw,pitch:d.pitch},[e])}function Nn(e,t,n){for(const r of t<0?[0,1,2]:[t])d.coeffs[3*e+r]=n;R()}function In(e){if(A&&A.i===e)d.coeffs=A.coeffs,A=null,F.setOnly(null);else{const t=A?A.coeffs:Float64Array.from(d.coeffs);A={i:e,coeffs:t},d.coeffs=new Float64Array(27);for(let n=0;n<3;n++)d.coeffs[3*e+n]=t[3*e+n];F.setOnly(e)}R()}function Bn(){const e=t=>y(t);e("file").addEventListener("change",()=>{const t=e("file").files?.[0];t&&Ie(t),e("file").value=""}),document.addEventListener("dragover",t=>{t.preventDefault(),document.body.classList.add("dragging")}),document.addEventListener("dragleave",()=>document.body.classList.remove("dragging")),document.addEventListener("drop",t=>{t.preventDefault(),document.body.classList.remove("dragging");const n=t.dataTransfer?.files?.[0];n&&Ie(n)});for(const t of["layout","sanitize","max-pixels"])y(t).addEventListener("change",()=>{Q&&xe(Q.bytes,Q.name)});e("exposure").addEventListener("input",()=>{d.exposureStops=Number(e("exposure").value),y("exposure-out").textContent=d.exposureStops.toFixed(1),R()}),y("tonemap").addEventListener("change",()=>{d.tonemap=y("tonemap").value,R()});for(const t of["yaw","pitch"])e(t).addEventListener("input",()=>{d[t]=Number(e(t).value),y(`${t}-out`).textContent=`${d[t]}°`,R(),Un()});e("background").addEventListener("change",()=>{d.showBackground=e("background").checked,d.requestFrame()}),y("object").addEventListener("change",()=>d.setObject(y("object").value)),y("reset-view").addEventListener("click",()=>{Object.assign(d.orbit,{yawDeg:0,pitchDeg:0,zoom:1}),d.requestFrame()}),y("reset").addEventListener("click",()=>{d.coeffs=Float64Array.from(d.original),A=null,F.setOnly(null),R()}),y("zero").addEventListener("click",()=>{d.coeffs=new Float64Array(27),A=null,F.setOnly(null),R()});for(const t of document.querySelectorAll("input[name=mode]"))t.addEventListener("change",()=>{const n=t.value;if(n==="grey")for(let r=0;r<9;r++){const o=we(d.coeffs[3*r],d.coeffs[3*r+1],d.coeffs[3*r+2]);d.coeffs.fill(o,3*r,3*r+3)}F.setMode(n),R()});new ResizeObserver(()=>d.requestFrame()).observe(d.canvas())}async function On(){try{const e=await fetch("api/probe");if(e.status===200){const t=decodeURIComponent(e.headers.get("x-sh9-name")??"probe");xe(await e.arrayBuffer(),t);return}}catch{}L(!0),S=ne++,re({type:"embedded",id:S,yaw:d.yaw,pitch:d.pitch})}async function Sn(){L(!0),await Gt(),y("version").textContent=Et(),F=new bn(y("coeff-table"),_t(),{onEdit:Nn,onOnly:In}),Ye=new An(n=>{d.coeffs=n,R()},()=>d.coeffs,()=>({yaw:d.yaw,pitch:d.pitch})),qe=new vn(Tn,n=>pt(n,d.effective,d.info?.name??"sh9 viewer",Ln()));const{renderer:e,note:t}=await Qt(d.canvas(),Kt(location.search),Jt(location.search));d.setRenderer(e),e.onLost=n=>q(n),document.body.dataset.backend=e.kind,y("status").textContent=`${e.kind==="webgpu"?"WebGPU":"WebGL2"} — ${e.description}${t?` — ${t}`:""}`,En(d.canvas(),d.orbit,()=>d.requestFrame()),Bn(),Ke(),await On()}function Ln(){const e=[];return d.coeffs.some((n,r)=>n!==d.original[r])&&e.push("coefficients edited in the sh9 viewer"),(d.yaw||d.pitch)&&e.push(`environment rotated: yaw ${d.yaw} deg about +y, then pitch ${d.pitch} deg about +x (R = Ry(yaw) Rx(pitch))`),e}Sn().catch(e=>{q(`the viewer could not start: ${Xe(e)}`),document.body.dataset.state="failed"});async function Dn(){const e=await d.renderer.capture(d.frame());let t="";for(let n=0;n<e.data.length;n+=32768)t+=String.fromCharCode(...e.data.subarray(n,n+32768));return{width:e.width,height:e.height,rgba:btoa(t)}}window.sh9={app:d,fmtShort:_e,bench:Mn,capture:Dn,idle:()=>d.renderer.idle()};
