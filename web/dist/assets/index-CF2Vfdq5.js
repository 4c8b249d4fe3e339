(function(){const e=document.createElement("link").relList;if(e&&e.supports&&e.supports("modulepreload"))return;for(const o of document.querySelectorAll('link[rel="modulepreload"]'))r(o);new MutationObserver(o=>{for(const i of o)if(i.type==="childList")for(const a of i.addedNodes)a.tagName==="LINK"&&a.rel==="modulepreload"&&r(a)}).observe(document,{childList:!0,subtree:!0});function t(o){const i={};return o.integrity&&(i.integrity=o.integrity),o.referrerPolicy&&(i.referrerPolicy=o.referrerPolicy),o.crossOrigin==="use-credentials"?i.credentials="include":o.crossOrigin==="anonymous"?i.credentials="omit":i.credentials="same-origin",i}function r(o){if(o.ep)return;o.ep=!0;const i=t(o);fetch(o.href,i)}})();const O=(n,e)=>n[0]*e[0]+n[1]*e[1]+n[2]*e[2],Pe=(n,e)=>[n[0]+e[0],n[1]+e[1],n[2]+e[2]],je=(n,e)=>[n[0]-e[0],n[1]-e[1],n[2]-e[2]],te=(n,e)=>[n[0]*e,n[1]*e,n[2]*e],ct=(n,e)=>[n[1]*e[2]-n[2]*e[1],n[2]*e[0]-n[0]*e[2],n[0]*e[1]-n[1]*e[0]],ze=n=>Math.sqrt(O(n,n));function ut(n){const e=ze(n);return e>0?te(n,1/e):[0,0,1]}function $e(){return[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}function lt(n,e){const t=$e();for(let r=0;r<4;r++)for(let o=0;o<4;o++){let i=0;for(let a=0;a<4;a++)i+=n[r][a]*e[a][o];t[r][o]=i}return t}function de(n){const e=new Float32Array(16);for(let t=0;t<4;t++)for(let r=0;r<4;r++)e[4*t+r]=n[r][t];return e}function ft(n){return[[n[0],n[1],n[2]],[n[3],n[4],n[5]],[n[6],n[7],n[8]]]}function dt(n){return[0,1,2].map(e=>[0,1,2].map(t=>n[t][e]))}function We(n,e){return[0,1,2].map(t=>[0,1,2].map(r=>n[t][0]*e[0][r]+n[t][1]*e[1][r]+n[t][2]*e[2][r]))}const Ve=[[1,0,0],[0,1,0],[0,0,-1]];function ht(n){const e=gt(n),t=We(Ve,e.slice(0,3).map(r=>r.slice(0,3)));return[[...t[0],0],[...t[1],0],[...t[2],0],[0,0,0,1]]}function gt(n){const e=n[0][0],t=n[0][1],r=n[0][2],o=n[1][0],i=n[1][1],a=n[1][2],s=n[2][0],c=n[2][1],f=n[2][2],u=i*f-a*c,l=-(o*f-a*s),g=o*c-i*s,_=e*u+t*l+r*g,p=_!==0?1/_:0;return[[u*p,l*p,g*p,0],[-(t*f-r*c)*p,(e*f-r*s)*p,-(e*c-t*s)*p,0],[(t*a-r*i)*p,-(e*a-r*o)*p,(e*i-t*o)*p,0],[0,0,0,1]]}const qe=()=>({yawDeg:0,pitchDeg:0,zoom:1,fovDeg:40}),Me=.95,_t=1.05;function pt(n,e,t,r,o,i,a){const[s,c]=[Me*i,Me*a];let f=0;for(let u=0;u<8;u++){const l=[u&1?n.max[0]:n.min[0],u&2?n.max[1]:n.min[1],u&4?n.max[2]:n.min[2]],g=je(l,e),_=O(g,o);f=Math.max(f,Math.abs(O(g,t))/s-_,Math.abs(O(g,r))/c-_)}return Math.max(f,_t*He(n))}const He=n=>.5*ze(je(n.max,n.min));function mt(n,e,t,r){const o=Math.max(t,1)/Math.max(r,1),i=Math.min(Math.max(n.fovDeg,1),170),a=Math.tan(i*Math.PI/360),s=Math.max(He(e),1e-6),c=te(Pe(e.min,e.max),.5),f=n.yawDeg*Math.PI/180,u=Math.min(Math.max(n.pitchDeg,-90),90)*Math.PI/180,l=[Math.cos(u)*Math.sin(f),Math.sin(u),Math.cos(u)*Math.cos(f)],g=te(l,-1),_=[Math.cos(f),0,-Math.sin(f)],p=ut(ct(_,g)),m=Math.max(pt(e,c,_,p,g,a*o,a)*n.zoom,1e-6),v=Pe(c,te(l,m)),R=(m+s)*1.01+.001,b=Math.max(m-s,R*1e-4)*.99;return{eye:v,right:_,up:p,forward:g,fovYDeg:i,aspect:o,near:b,far:R}}function bt(n){const{right:e,up:t,forward:r,eye:o}=n;return[[e[0],e[1],e[2],-O(e,o)],[t[0],t[1],t[2],-O(t,o)],[-r[0],-r[1],-r[2],O(r,o)],[0,0,0,1]]}function vt(n){const e=1/Math.tan(n.fovYDeg*Math.PI/360),t=n.near,r=n.far;return[[e/n.aspect,0,0,0],[0,e,0,0],[0,0,r/(t-r),t*r/(t-r)],[0,0,-1,0]]}const Xe=[1,1,1,1];function wt(n=96){const e=Math.max(2,Math.floor(n/2)),t=Math.max(3,n),r=(e+1)*(t+1),o=new Float32Array(3*r),i=new Float32Array(2*r);let a=0;for(let f=0;f<=e;f++){const u=Math.PI*f/e;for(let l=0;l<=t;l++){const g=2*Math.PI*l/t;o.set([Math.sin(u)*Math.sin(g),Math.cos(u),Math.sin(u)*Math.cos(g)],3*a),i.set([l/t,f/e],2*a),a++}}const s=Ye(e,t);return{name:"sphere",parts:[{positions:o,normals:o.slice(),uvs:i,indices:s,baseColor:Xe}],box:{min:[-1,-1,-1],max:[1,1,1]}}}function xt(n=96){const e=Math.max(3,Math.floor(n/2)),t=Math.max(3,n),r=.7,o=.3,i=(e+1)*(t+1),a=new Float32Array(3*i),s=new Float32Array(3*i),c=new Float32Array(2*i);let f=0;for(let l=0;l<=e;l++){const g=-(2*Math.PI*l)/e;for(let _=0;_<=t;_++){const p=2*Math.PI*_/t,m=[Math.cos(g)*Math.sin(p),Math.sin(g),Math.cos(g)*Math.cos(p)];a.set([(r+o*Math.cos(g))*Math.sin(p),o*Math.sin(g),(r+o*Math.cos(g))*Math.cos(p)],3*f),s.set(m,3*f),c.set([_/t,l/e],2*f),f++}}return{name:"torus",parts:[{positions:a,normals:s,uvs:c,indices:Ye(e,t),baseColor:Xe}],box:{min:[-1,-.3,-1],max:[1,.3,1]}}}function Ye(n,e){const t=new Uint32Array(6*n*e);let r=0;for(let o=0;o<n;o++)for(let i=0;i<e;i++){const a=o*(e+1)+i,s=a+1,c=a+e+1,f=c+1;t.set([a,c,s,s,c,f],r),r+=6}return t}const yt={linear:0,reinhard:1,aces:2},xe=2,Et=1;function Rt(n){return{right:n.right,up:n.up,forward:n.forward,tanHalf:Math.tan(n.fovYDeg*Math.PI/360)}}const pe=128,me=64,Ue=512;function Ke(){const n=d.coeffNames();var e=jt(n[0],n[1]);return d.__wbindgen_free(n[0],n[1]*4,4),e}function At(n,e,t){const r=+t;let o,i,a,s;try{o=X(n,d.__wbindgen_malloc),i=y,a=X(e,d.__wbindgen_malloc),s=y}catch(u){throw a&&d.__wbindgen_free(a,s*4,4),o&&d.__wbindgen_free(o,i*4,4),u}const c=d.errorRgba8(o,i,a,s,r);var f=Qe(c[0],c[1]).slice();return d.__wbindgen_free(c[0],c[1]*1,1),f}function Tt(n,e,t,r,o){let s,c,f,u,l,g;try{s=X(n,d.__wbindgen_malloc),c=y,f=X(e,d.__wbindgen_malloc),u=y,l=F(o,d.__wbindgen_malloc),g=y}catch(m){throw l&&d.__wbindgen_free(l,g*8,8),f&&d.__wbindgen_free(f,u*4,4),s&&d.__wbindgen_free(s,c*4,4),m}const _=d.errorStats(s,c,f,u,128,64,l,g);if(_[3])throw N(_[2]);var p=I(_[0],_[1]).slice();return d.__wbindgen_free(_[0],_[1]*8,8),p}function Pt(n,e,t,r){let o,i;try{let c,f,u,l,g,_,p,m;try{c=Y(n,d.__wbindgen_malloc,d.__wbindgen_realloc),f=y,u=F(e,d.__wbindgen_malloc),l=y,g=Y(t,d.__wbindgen_malloc,d.__wbindgen_realloc),_=y,p=$t(r,d.__wbindgen_malloc),m=y}catch(R){throw p&&(d.__externref_drop_slice(p,m),d.__wbindgen_free(p,m*4,4)),g&&d.__wbindgen_free(g,_*1,1),u&&d.__wbindgen_free(u,l*8,8),c&&d.__wbindgen_free(c,f*1,1),R}const v=d.exportText(c,f,u,l,g,_,p,m);var a=v[0],s=v[1];if(v[3])throw a=0,s=0,N(v[2]);return o=a,i=s,S(a,s)}finally{d.__wbindgen_free(o,i,1)}}function Mt(n){const e=F(n,d.__wbindgen_malloc),t=y,r=d.matrices(e,t);if(r[3])throw N(r[2]);var o=I(r[0],r[1]).slice();return d.__wbindgen_free(r[0],r[1]*8,8),o}function Ut(n){const e=F(n,d.__wbindgen_malloc),t=y,r=d.minIrradiance(e,t);if(r[3])throw N(r[2]);var o=I(r[0],r[1]).slice();return d.__wbindgen_free(r[0],r[1]*8,8),o}function Fe(n,e,t){const r=+e,o=+t,i=X(n,d.__wbindgen_malloc),a=y,s=d.previewRgba8(i,a,r,o);var c=Qe(s[0],s[1]).slice();return d.__wbindgen_free(s[0],s[1]*1,1),c}function Ft(){let n,e;try{const t=d.projectShaderConstants();return n=t[0],e=t[1],S(t[0],t[1])}finally{d.__wbindgen_free(n,e,1)}}function Bt(n,e,t){const r=+e,o=+t,i=F(n,d.__wbindgen_malloc),a=y,s=d.rotateCoeffs(i,a,r,o);if(s[3])throw N(s[2]);var c=I(s[0],s[1]).slice();return d.__wbindgen_free(s[0],s[1]*8,8),c}function Nt(n,e){const t=d.rotationMatrix(n,e);var r=I(t[0],t[1]).slice();return d.__wbindgen_free(t[0],t[1]*8,8),r}function Gt(n,e){const t=d.rotationUniform(n,e);var r=Je(t[0],t[1]).slice();return d.__wbindgen_free(t[0],t[1]*4,4),r}function It(n,e,t){const i=F(n,d.__wbindgen_malloc),a=y,s=d.shIrradianceMap(i,a,128,64);if(s[3])throw N(s[2]);var c=Je(s[0],s[1]).slice();return d.__wbindgen_free(s[0],s[1]*4,4),c}function Lt(){let n,e;try{const t=d.version();return n=t[0],e=t[1],S(t[0],t[1])}finally{d.__wbindgen_free(n,e,1)}}function Ot(n,e,t){const r=+t;let o,i,a,s;try{o=F(n,d.__wbindgen_malloc),i=y,a=Y(e,d.__wbindgen_malloc,d.__wbindgen_realloc),s=y}catch(u){throw a&&d.__wbindgen_free(a,s*1,1),o&&d.__wbindgen_free(o,i*8,8),u}const c=d.windowApply(o,i,a,s,r);if(c[3])throw N(c[2]);var f=I(c[0],c[1]).slice();return d.__wbindgen_free(c[0],c[1]*8,8),f}function St(n,e){let t,r,o,i;try{t=F(n,d.__wbindgen_malloc),r=y,o=Y(e,d.__wbindgen_malloc,d.__wbindgen_realloc),i=y}catch(c){throw o&&d.__wbindgen_free(o,i*1,1),t&&d.__wbindgen_free(t,r*8,8),c}const a=d.windowAuto(t,r,o,i);if(a[3])throw N(a[2]);var s=I(a[0],a[1]).slice();return d.__wbindgen_free(a[0],a[1]*8,8),s}function Ct(n,e){let t,r,o,i;try{t=F(n,d.__wbindgen_malloc),r=y,o=F(e,d.__wbindgen_malloc),i=y}catch(c){throw o&&d.__wbindgen_free(o,i*8,8),t&&d.__wbindgen_free(t,r*8,8),c}const a=d.windowChange(t,r,o,i);if(a[3])throw N(a[2]);var s=I(a[0],a[1]).slice();return d.__wbindgen_free(a[0],a[1]*8,8),s}function kt(){return{__proto__:null,"./sh9_wasm_bg.js":{__proto__:null,__wbg_Error_208446807d0d1e30:function(e,t){return Error(S(e,t))},__wbg___wbindgen_string_get_7ce8eee7fd327545:function(e,t){const r=t,o=typeof r=="string"?r:void 0;var i=zt(o)?0:Y(o,d.__wbindgen_malloc,d.__wbindgen_realloc),a=y;oe().setInt32((e>>>0)+4,a,!0),oe().setInt32((e>>>0)+0,i,!0)},__wbg___wbindgen_throw_4c88d8bf264fd984:function(e,t){throw new Error(S(e,t))},__wbindgen_generic_0000000000000001:function(e,t){return S(e,t)},__wbindgen_init_externref_table:function(){const e=d.__wbindgen_externrefs;e.set(0,void 0),e.set(1024,void 0),e.set(1025,null),e.set(1026,!0),e.set(1027,!1)}}}}typeof FinalizationRegistry>"u"||new FinalizationRegistry(n=>d.__wbg_envmap_free(n,1));typeof FinalizationRegistry>"u"||new FinalizationRegistry(n=>d.__wbg_gpuupload_free(n,1));typeof FinalizationRegistry>"u"||new FinalizationRegistry(n=>d.__wbg_lights_free(n,1));function Dt(n){const e=d.__externref_table_alloc();return d.__wbindgen_externrefs.set(e,n),e}function Je(n,e){return n=n>>>0,Ze().subarray(n/4,n/4+e)}function I(n,e){return n=n>>>0,et().subarray(n/8,n/8+e)}function jt(n,e){n=n>>>0;const t=oe(),r=[];for(let o=n;o<n+4*e;o+=4)r.push(d.__wbindgen_externrefs.get(t.getUint32(o,!0)));return d.__externref_drop_slice(n,e),r}function Qe(n,e){return n=n>>>0,V().subarray(n/1,n/1+e)}let L=null;function oe(){return(L===null||L.buffer.detached===!0||L.buffer.detached===void 0&&L.buffer!==d.memory.buffer)&&(L=new DataView(d.memory.buffer)),L}let z=null;function Ze(){return(z===null||z.byteLength===0)&&(z=new Float32Array(d.memory.buffer)),z}let $=null;function et(){return($===null||$.byteLength===0)&&($=new Float64Array(d.memory.buffer)),$}function S(n,e){return n=n>>>0,Vt(V().subarray(n,n+e))}let W=null;function V(){return(W===null||W.byteLength===0)&&(W=new Uint8Array(d.memory.buffer)),W}function zt(n){return n==null}function X(n,e){const t=e(n.length*4,4)>>>0;return Ze().set(n,t/4),y=n.length,t}function F(n,e){const t=e(n.length*8,8)>>>0;return et().set(n,t/8),y=n.length,t}function $t(n,e){const t=e(n.length*4,4)>>>0;for(let r=0;r<n.length;r++){const o=Dt(n[r]);oe().setUint32(t+4*r,o,!0)}return y=n.length,t}function Y(n,e,t){if(t===void 0){const s=q.encode(n),c=e(s.length,1)>>>0;return V().subarray(c,c+s.length).set(s),y=s.length,c}let r=n.length,o=e(r,1)>>>0;const i=V();let a=0;for(;a<r;a++){const s=n.charCodeAt(a);if(s>127)break;i[o+a]=s}if(a!==r){a!==0&&(n=n.slice(a)),o=t(o,r,r=a+n.length*3,1)>>>0;const s=V().subarray(o+a,o+r),c=q.encodeInto(n,s);a+=c.written,o=t(o,r,a,1)>>>0}return y=a,o}function N(n){const e=d.__wbindgen_externrefs.get(n);return d.__externref_table_dealloc(n),e}let ne=new TextDecoder("utf-8",{ignoreBOM:!0});ne.decode();const Wt=2146435072;let he=0;function Vt(n){return he+=n.length,he>=Wt&&(ne=new TextDecoder("utf-8",{ignoreBOM:!0}),ne.decode(),he=n.length),ne.decode(n)}const q=new TextEncoder;"encodeInto"in q||(q.encodeInto=function(n,e){const t=q.encode(n);return e.set(t),{read:n.length,written:t.length}});let y=0,d;function qt(n,e){return d=n.exports,L=null,z=null,$=null,W=null,d.__wbindgen_start(),d}async function Ht(n,e){if(typeof Response=="function"&&n instanceof Response){if(!n.ok)throw new Error(`failed to fetch Wasm: ${n.status} ${n.statusText} fetching '${n.url}'`);if(typeof WebAssembly.instantiateStreaming=="function")try{return await WebAssembly.instantiateStreaming(n,e)}catch(o){if(t(n.type)&&n.headers.get("Content-Type")!=="application/wasm")console.warn("`WebAssembly.instantiateStreaming` failed because your server does not serve Wasm with `application/wasm` MIME type. Falling back to `WebAssembly.instantiate` which is slower. Original error:\n",o);else throw o}const r=await n.arrayBuffer();return await WebAssembly.instantiate(r,e)}else{const r=await WebAssembly.instantiate(n,e);return r instanceof WebAssembly.Instance?{instance:r,module:n}:r}function t(r){switch(r){case"basic":case"cors":case"default":return!0}return!1}}let j;async function Xt(n){return d!==void 0?d:(j===void 0&&(j=Yt(n),j.catch(()=>{j=void 0})),j)}async function Yt(n){n!==void 0&&(Object.getPrototypeOf(n)===Object.prototype?{module_or_path:n}=n:console.warn("using deprecated parameters for the initialization function; pass a single object instead")),n===void 0&&(n=new URL(""+new URL("sh9_wasm_bg-CrID1Zdu.wasm",import.meta.url).href,import.meta.url));const e=kt();(typeof n=="string"||typeof Request=="function"&&n instanceof Request||typeof URL=="function"&&n instanceof URL)&&(n=fetch(n));const{instance:t,module:r}=await Ht(await n,e);return qt(t)}let Be=null;function Kt(){return Be??=Xt(),Be}class Jt{renderer;orbit=qe();original=new Float64Array(27);coeffs=new Float64Array(27);info=null;yaw=0;pitch=0;exposureStops=0;tonemap="aces";showBackground=!0;object="sphere";meshes={sphere:wt(),torus:xt(),mesh:null};exact=null;exactFor={yaw:0,pitch:0};gpuProjection=null;gpuLighting=!1;effective=new Float64Array(27);shMap=new Float32Array(3*pe*me);stats={mean:0,max:0,min:[0,0,0]};frameQueued=!1;get exposure(){return Math.pow(2,this.exposureStops)}setRenderer(e){this.renderer=e,e.setMesh(this.meshes[this.object])}setObject(e){const t=this.meshes[e];t&&(this.object=e,this.renderer.setMesh(t),this.requestFrame())}lightingChanged(){if(this.effective=Float64Array.from(Bt(this.coeffs,this.yaw,this.pitch)),this.shMap=It(this.effective),this.exact){const e=Tt(this.shMap,this.exact,pe,me,this.effective);this.stats={mean:e[0],max:e[1],min:[e[2],e[3],e[4]]}}this.requestFrame()}requestFrame(){this.frameQueued||(this.frameQueued=!0,requestAnimationFrame(()=>{this.frameQueued=!1,this.draw()}))}canvas(){return document.getElementById("view")}frame(){const e=this.canvas(),t=Math.min(window.devicePixelRatio||1,2),r=Math.max(1,Math.round(e.clientWidth*t)),o=Math.max(1,Math.round(e.clientHeight*t)),i=this.meshes[this.object],a=mt(this.orbit,i.box,r,o);return{width:r,height:o,camera:a,viewProj:lt(vt(a),bt(a)),model:$e(),irradiance:Mt(this.effective),exposure:this.exposure,tonemap:yt[this.tonemap],envRotation:ft(Nt(this.yaw,this.pitch)),showBackground:this.showBackground,clear:[.16,.17,.19],gpuLighting:this.gpuLighting?{source:this.lightSource(),rotation:Float32Array.from(Gt(this.yaw,this.pitch))}:void 0}}lightSource(){const e=this.coeffs.some((t,r)=>t!==this.original[r]);return this.gpuProjection&&!e?"projected":Float64Array.from(this.coeffs)}draw(){this.renderer.render(this.frame()),document.body.dataset.frames=String(Number(document.body.dataset.frames??0)+1)}}const Qt={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_main + crates/sh9-render/src/shaders/sh9.wgsl:fs_main",blocks:[{name:"Uniforms_block_0Vertex",binding:0},{name:"Uniforms_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_1_fs",binding:1}],vertex:`#version 300 es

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

`},Zt={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_background + crates/sh9-render/src/shaders/sh9.wgsl:fs_background",blocks:[{name:"Uniforms_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_3_fs",binding:3}],vertex:`#version 300 es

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

`},en={entryPoints:"crates/sh9-render/src/shaders/sh9.wgsl:vs_background + web/src/gpu/background.wgsl:fs_env",blocks:[{name:"Params_block_0Fragment",binding:0}],samplers:[{name:"_group_0_binding_1_fs",binding:1}],vertex:`#version 300 es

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

`},K=416,tn=192,ye=112;function ie(n,e,t){const r=new ArrayBuffer(K),o=new Float32Array(r),i=new Uint32Array(r);o.set(de(n.viewProj),0),o.set(de(n.model),16),o.set(de(ht(n.model)),32);for(let a=0;a<3;a++)for(let s=0;s<16;s++)o[48+16*a+s]=n.irradiance[16*a+s];return o.set(e.slice(0,4),96),o[100]=n.exposure,i[101]=n.tonemap,i[102]=t,i[103]=0,r}function tt(n){const e=Rt(n.camera),t=We(dt(n.envRotation),Ve),r=new Float32Array(ye/4);return r.set([...e.right,0,...e.up,0,...e.forward,0],0),r.set([...t[0],0,...t[1],0,...t[2],0],12),r.set([n.width,n.height,e.tanHalf,n.camera.aspect],24),r}function nn(n){return n[0][0]*(n[1][1]*n[2][2]-n[1][2]*n[2][1])-n[0][1]*(n[1][0]*n[2][2]-n[1][2]*n[2][0])+n[0][2]*(n[1][0]*n[2][1]-n[1][1]*n[2][0])}function nt(n){return xe|(nn(n.model)<0?Et:0)}const rn=0,on=1,an=1,Ne=3;function ge(n,e){const t=n.createProgram();for(const[r,o]of[[n.VERTEX_SHADER,e.vertex],[n.FRAGMENT_SHADER,e.fragment]]){const i=n.createShader(r);if(n.shaderSource(i,o),n.compileShader(i),!n.getShaderParameter(i,n.COMPILE_STATUS))throw new Error(`WebGL2 shader (${e.entryPoints}): ${n.getShaderInfoLog(i)}`);n.attachShader(t,i)}if(n.linkProgram(t),!n.getProgramParameter(t,n.LINK_STATUS))throw new Error(`WebGL2 program (${e.entryPoints}): ${n.getProgramInfoLog(t)}`);n.useProgram(t);for(const r of e.blocks){const o=n.getUniformBlockIndex(t,r.name);if(o===n.INVALID_INDEX)throw new Error(`WebGL2 program (${e.entryPoints}): no uniform block ${r.name}`);n.uniformBlockBinding(t,o,r.binding)}for(const r of e.samplers){const o=n.getUniformLocation(t,r.name);if(o===null)throw new Error(`WebGL2 program (${e.entryPoints}): no sampler ${r.name}`);n.uniform1i(o,r.binding)}return n.useProgram(null),t}class Ge{constructor(e){this.canvas=e;const t=e.getContext("webgl2",{antialias:!1,preserveDrawingBuffer:!0,alpha:!1});if(!t)throw new Error("this browser has neither WebGPU nor WebGL2");if(!t.getExtension("EXT_color_buffer_float"))throw new Error("WebGL2 without EXT_color_buffer_float (needed to draw the background)");this.gl=t;const r=t.getExtension("WEBGL_debug_renderer_info");this.description=String(r?t.getParameter(r.UNMASKED_RENDERER_WEBGL):t.getParameter(t.RENDERER)),this.surface=ge(t,Qt),this.bgDraw=ge(t,Zt),this.envLookup=ge(t,en),this.surfaceUbo=this.ubo(K),this.bgUbo=this.ubo(K),this.paramsUbo=this.ubo(ye),this.env=t.createTexture(),this.white=this.rgba8(new Uint8Array([255,255,255,255]),1,1),this.emptyVao=t.createVertexArray(),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}canvas;kind="webgl2";description="";gl;surface;bgDraw;envLookup;env;white;parts=[];emptyVao;surfaceUbo;bgUbo;paramsUbo;targets=null;ubo(e){const t=this.gl,r=t.createBuffer();return t.bindBuffer(t.UNIFORM_BUFFER,r),t.bufferData(t.UNIFORM_BUFFER,e,t.DYNAMIC_DRAW),t.bindBuffer(t.UNIFORM_BUFFER,null),r}upload(e,t){const r=this.gl;r.bindBuffer(r.UNIFORM_BUFFER,e),r.bufferSubData(r.UNIFORM_BUFFER,0,t),r.bindBufferBase(r.UNIFORM_BUFFER,rn,e)}bindTexture(e,t){const r=this.gl;r.activeTexture(r.TEXTURE0+e),r.bindTexture(r.TEXTURE_2D,t)}rgba8(e,t,r){const o=this.gl,i=o.createTexture();return o.bindTexture(o.TEXTURE_2D,i),o.pixelStorei(o.UNPACK_COLORSPACE_CONVERSION_WEBGL,o.NONE),e instanceof Uint8Array?o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,t,r,0,o.RGBA,o.UNSIGNED_BYTE,e):o.texImage2D(o.TEXTURE_2D,0,o.SRGB8_ALPHA8,o.RGBA,o.UNSIGNED_BYTE,e),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MIN_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_MAG_FILTER,o.LINEAR),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_S,o.REPEAT),o.texParameteri(o.TEXTURE_2D,o.TEXTURE_WRAP_T,o.REPEAT),i}float32(e,t,r,o){const i=this.gl;i.bindTexture(i.TEXTURE_2D,e),i.pixelStorei(i.UNPACK_ALIGNMENT,4),i.texImage2D(i.TEXTURE_2D,0,i.RGBA32F,t,r,0,i.RGBA,i.FLOAT,o),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MIN_FILTER,i.NEAREST),i.texParameteri(i.TEXTURE_2D,i.TEXTURE_MAG_FILTER,i.NEAREST)}setEnvironment(e,t,r){this.float32(this.env,t,r,e)}setMesh(e){const t=this.gl;for(const r of this.parts)t.deleteVertexArray(r.vao),r.buffers.forEach(o=>t.deleteBuffer(o)),r.tex!==this.white&&t.deleteTexture(r.tex);this.parts=e.parts.map(r=>{const o=t.createVertexArray();t.bindVertexArray(o);const i=[];[[r.positions,3],[r.normals,3],[r.uvs,2]].forEach(([c,f],u)=>{const l=t.createBuffer();t.bindBuffer(t.ARRAY_BUFFER,l),t.bufferData(t.ARRAY_BUFFER,c,t.STATIC_DRAW),t.enableVertexAttribArray(u),t.vertexAttribPointer(u,f,t.FLOAT,!1,0,0),i.push(l)});const a=t.createBuffer();t.bindBuffer(t.ELEMENT_ARRAY_BUFFER,a),t.bufferData(t.ELEMENT_ARRAY_BUFFER,r.indices,t.STATIC_DRAW),i.push(a),t.bindVertexArray(null);const s=r.texture?this.rgba8(r.texture,r.texture.width,r.texture.height):this.white;return{vao:o,buffers:i,count:r.indices.length,tex:s,baseColor:r.baseColor}})}framebuffer(e,t){const r=this.gl,o=r.createFramebuffer();r.bindFramebuffer(r.FRAMEBUFFER,o),e(r);const i=r.checkFramebufferStatus(r.FRAMEBUFFER);if(i!==r.FRAMEBUFFER_COMPLETE)throw new Error(`WebGL2 ${t} framebuffer incomplete (0x${i.toString(16)})`);return o}renderbuffer(e,t,r){const o=this.gl,i=o.createRenderbuffer();return o.bindRenderbuffer(o.RENDERBUFFER,i),o.renderbufferStorage(o.RENDERBUFFER,e,t,r),i}ensureTargets(e,t){const r=this.targets;if(r&&r.width===e&&r.height===t)return r;const o=this.gl;r&&(o.deleteFramebuffer(r.frame),o.deleteFramebuffer(r.bg),o.deleteTexture(r.bgTex),r.renderbuffers.forEach(u=>o.deleteRenderbuffer(u)));const i=this.renderbuffer(o.RGBA8,e,t),a=this.renderbuffer(o.DEPTH_COMPONENT24,e,t),s=this.framebuffer(u=>{u.framebufferRenderbuffer(u.FRAMEBUFFER,u.COLOR_ATTACHMENT0,u.RENDERBUFFER,i),u.framebufferRenderbuffer(u.FRAMEBUFFER,u.DEPTH_ATTACHMENT,u.RENDERBUFFER,a)},"frame"),c=o.createTexture();this.float32(c,e,t,null);const f=this.framebuffer(u=>u.framebufferTexture2D(u.FRAMEBUFFER,u.COLOR_ATTACHMENT0,u.TEXTURE_2D,c,0),"background");return o.bindFramebuffer(o.FRAMEBUFFER,null),this.targets={width:e,height:t,frame:s,bgTex:c,bg:f,renderbuffers:[i,a]},this.targets}drawBackground(e,t){const r=this.gl;r.disable(r.DEPTH_TEST),r.bindVertexArray(this.emptyVao),r.bindFramebuffer(r.FRAMEBUFFER,t.bg),r.useProgram(this.envLookup),this.upload(this.paramsUbo,tt(e)),this.bindTexture(an,this.env),r.drawArrays(r.TRIANGLES,0,3),r.bindFramebuffer(r.FRAMEBUFFER,t.frame),r.useProgram(this.bgDraw),this.upload(this.bgUbo,ie(e,[1,1,1,1],xe)),this.bindTexture(Ne,t.bgTex),r.drawArrays(r.TRIANGLES,0,3),this.bindTexture(Ne,null)}draw(e){const t=this.gl,{width:r,height:o}=e,i=this.ensureTargets(r,o);t.viewport(0,0,r,o),t.bindFramebuffer(t.FRAMEBUFFER,i.frame);const a=e.clear.map(c=>Math.min(Math.max(c,0),1));t.clearColor(a[0],a[1],a[2],1),t.clearDepth(1),t.clear(t.COLOR_BUFFER_BIT|t.DEPTH_BUFFER_BIT),t.disable(t.CULL_FACE),e.showBackground&&this.drawBackground(e,i),t.bindFramebuffer(t.FRAMEBUFFER,i.frame),t.enable(t.DEPTH_TEST),t.depthFunc(t.LESS),t.frontFace(t.CW),t.useProgram(this.surface);const s=nt(e);for(const c of this.parts)this.upload(this.surfaceUbo,ie(e,c.baseColor,s)),this.bindTexture(on,c.tex),t.bindVertexArray(c.vao),t.drawElements(t.TRIANGLES,c.count,t.UNSIGNED_INT,0);return t.bindVertexArray(null),i}render(e){const{width:t,height:r}=e;(this.canvas.width!==t||this.canvas.height!==r)&&(this.canvas.width=t,this.canvas.height=r);const o=this.draw(e),i=this.gl;i.bindFramebuffer(i.READ_FRAMEBUFFER,o.frame),i.bindFramebuffer(i.DRAW_FRAMEBUFFER,null),i.blitFramebuffer(0,0,t,r,0,r,t,0,i.COLOR_BUFFER_BIT,i.NEAREST),i.bindFramebuffer(i.FRAMEBUFFER,null)}async idle(){}async capture(e){this.render(e);const t=this.gl,{width:r,height:o}=e,i=new Uint8Array(4*r*o);return t.bindFramebuffer(t.FRAMEBUFFER,this.targets.frame),t.readPixels(0,0,r,o,t.RGBA,t.UNSIGNED_BYTE,i),t.bindFramebuffer(t.FRAMEBUFFER,null),{width:r,height:o,data:i}}}const sn=`// sh9.wgsl — irradiance environment maps as a quadratic form, per pixel.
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
`,cn=`// background.wgsl — the environment seen through every pixel, for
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
`,un=`// sh9 GPU projector: RH2001 eq. 10, L_lm = sum over texels of L Y_lm dOmega,
// for a latlong texture and a cube texture, reduced in a fixed order.
//
// The constants K00..K22 (basis, RH2001 eq. 3) and C1..C5 (RH2001 eq. 12)
// are not written here: the Rust side prepends them from the sh9 core
// (\`project::shader_source\`), so the shader and the core cannot disagree.
//
// Reduction (deterministic: the order of every sum is fixed by the sizes
// alone, never by scheduling): each workgroup of WG threads owns WG * PER
// consecutive items; thread t sums items t, t + WG, t + 2 WG, t + 3 WG in
// that order, then the workgroup sums its WG partials pairwise (a tree:
// stride WG/2, WG/4, ... 1) and writes one partial. \`reduce\` applies the
// same step to the partials until one is left; \`finish\` writes the result.
// Every sum is f32; the tree keeps the rounding error growing with log2 of
// the texel count rather than with the count.
//
// An accumulator is 28 f32: index 3 k + c is coefficient k (storage order
// L00, L1-1, L10, L11, L2-2, L2-1, L20, L21, L22), channel c (R, G, B);
// index 27 is the solid angle.

const WG: u32 = 64u;
const PER: u32 = 4u;
const NV: u32 = 28u;

struct Params {
    // Items (texels or partials) this pass reads.
    count: u32,
    // Latlong: width; cube: face edge.
    width: u32,
    // Latlong: height; cube: face edge.
    height: u32,
    // Workgroups along x of the dispatch (the grid is 2D past 65535).
    groups_x: u32,
}

// The result the shading reads directly: coefficients (rgb, w = 0), the
// solid-angle sum, and the three RH2001 eq. 12 matrices (R, G, B; symmetric,
// so column-major equals row-major).
struct ShOut {
    coeffs: array<vec4<f32>, 9>,
    solid_angle: vec4<f32>,
    irradiance: array<mat4x4<f32>, 3>,
}

@group(0) @binding(0) var<uniform> params: Params;
@group(0) @binding(1) var latlong_tex: texture_2d<f32>;
@group(0) @binding(2) var cube_tex: texture_2d_array<f32>;
// Latlong per-row factors, 3 vec4 per row (see \`project/tables.rs\`).
@group(0) @binding(3) var<storage, read> row_tab: array<vec4<f32>>;
// Latlong per-column integrals, 2 vec4 per column.
@group(0) @binding(4) var<storage, read> col_tab: array<vec4<f32>>;
// Cube: exact solid angle of each texel of one face (four-corner formula).
@group(0) @binding(5) var<storage, read> omega_tab: array<f32>;
@group(0) @binding(6) var<storage, read> partials_in: array<f32>;
@group(0) @binding(7) var<storage, read_write> partials_out: array<f32>;
@group(0) @binding(8) var<storage, read_write> result: ShOut;

var<workgroup> red: array<array<f32, 28>, 64>;

fn group_index(wg: vec3<u32>) -> u32 {
    return wg.x + wg.y * params.groups_x;
}

// Adds radiance \`l\` with per-coefficient weights \`w\` (Y_lm dOmega, or its
// exact integral over the texel) and solid angle \`omega\`.
fn add_texel(acc: ptr<function, array<f32, 28>>, w: array<f32, 9>, l: vec3<f32>, omega: f32) {
    for (var k = 0u; k < 9u; k++) {
        (*acc)[3u * k] += w[k] * l.r;
        (*acc)[3u * k + 1u] += w[k] * l.g;
        (*acc)[3u * k + 2u] += w[k] * l.b;
    }
    (*acc)[27] += omega;
}

// The workgroup's pairwise tree; thread 0 writes partial \`g\`.
fn tree_store(lid: u32, g: u32, acc: array<f32, 28>) {
    red[lid] = acc;
    workgroupBarrier();
    for (var s = WG / 2u; s > 0u; s = s / 2u) {
        if lid < s {
            for (var q = 0u; q < NV; q++) {
                red[lid][q] += red[lid + s][q];
            }
        }
        workgroupBarrier();
    }
    if lid == 0u {
        for (var q = 0u; q < NV; q++) {
            partials_out[g * NV + q] = red[0][q];
        }
    }
}

// Latlong: texel (x, y) carries the exact integral of each Y_lm over its
// footprint, the separable form of the core (\`sh9::projection\`): polar
// integrals per row times azimuthal integrals per column.
@compute @workgroup_size(64)
fn project_latlong(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            let x = n % params.width;
            let y = n / params.width;
            let l = textureLoad(latlong_tex, vec2<u32>(x, y), 0).rgb;
            let r0 = row_tab[3u * y];
            let r1 = row_tab[3u * y + 1u];
            let r2 = row_tab[3u * y + 2u];
            let c0 = col_tab[2u * x];
            let c1 = col_tab[2u * x + 1u];
            var w: array<f32, 9>;
            w[0] = r0.x;
            w[1] = r0.y;
            w[2] = r0.z * c0.x;
            w[3] = r0.z * c0.y;
            w[4] = r0.w * c0.y;
            w[5] = r0.w * c0.x;
            w[6] = r1.x * c0.z - r1.y;
            w[7] = r1.z * c0.w;
            w[8] = r1.w * c1.x - r2.x;
            add_texel(&acc, w, l, r2.y);
        }
    }
    tree_store(lid, g, acc);
}

// Direction (not normalised) of face coordinates (s, t), OpenGL cube-map
// convention (the core's \`CubeFace::dir\`; layers +X -X +Y -Y +Z -Z).
fn face_dir(face: u32, s: f32, t: f32) -> vec3<f32> {
    switch face {
        case 0u: { return vec3<f32>(1.0, -t, -s); }
        case 1u: { return vec3<f32>(-1.0, -t, s); }
        case 2u: { return vec3<f32>(s, 1.0, t); }
        case 3u: { return vec3<f32>(s, -1.0, -t); }
        case 4u: { return vec3<f32>(s, -t, 1.0); }
        default: { return vec3<f32>(-s, -t, -1.0); }
    }
}

// RH2001 eq. 3, no Condon-Shortley phase.
fn basis(d: vec3<f32>) -> array<f32, 9> {
    return array<f32, 9>(
        K00,
        K1 * d.y,
        K1 * d.z,
        K1 * d.x,
        K2M * d.x * d.y,
        K2M * d.y * d.z,
        K20 * (3.0 * d.z * d.z - 1.0),
        K2M * d.x * d.z,
        K22 * (d.x * d.x - d.y * d.y),
    );
}

// Cube: the basis at the texel centre times the texel's exact solid angle.
@compute @workgroup_size(64)
fn project_cube(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    let f = params.width;
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            let face = n / (f * f);
            let r = n % (f * f);
            let i = r % f;
            let j = r / f;
            let s = f32(2u * i + 1u) / f32(f) - 1.0;
            let t = f32(2u * j + 1u) / f32(f) - 1.0;
            let d = normalize(face_dir(face, s, t));
            let omega = omega_tab[r];
            let l = textureLoad(cube_tex, vec2<u32>(i, j), face, 0).rgb;
            var w = basis(d);
            for (var q = 0u; q < 9u; q++) {
                w[q] *= omega;
            }
            add_texel(&acc, w, l, omega);
        }
    }
    tree_store(lid, g, acc);
}

// One more level of the tree over the partials of the previous pass.
@compute @workgroup_size(64)
fn reduce(@builtin(workgroup_id) wg: vec3<u32>, @builtin(local_invocation_index) lid: u32) {
    let g = group_index(wg);
    var acc: array<f32, 28>;
    for (var k = 0u; k < PER; k++) {
        let n = g * WG * PER + k * WG + lid;
        if n < params.count {
            for (var q = 0u; q < NV; q++) {
                acc[q] += partials_in[n * NV + q];
            }
        }
    }
    tree_store(lid, g, acc);
}

// RH2001 eq. 12: the symmetric matrix of channel \`c\` of an accumulator.
fn channel_matrix(acc: array<f32, 28>, c: u32) -> mat4x4<f32> {
    var v = acc;
    let l00 = v[c];
    let l1m1 = v[3u + c];
    let l10 = v[6u + c];
    let l11 = v[9u + c];
    let l2m2 = v[12u + c];
    let l2m1 = v[15u + c];
    let l20 = v[18u + c];
    let l21 = v[21u + c];
    let l22 = v[24u + c];
    return mat4x4<f32>(
        vec4<f32>(C1 * l22, C1 * l2m2, C1 * l21, C2 * l11),
        vec4<f32>(C1 * l2m2, -C1 * l22, C1 * l2m1, C2 * l1m1),
        vec4<f32>(C1 * l21, C1 * l2m1, C3 * l20, C2 * l10),
        vec4<f32>(C2 * l11, C2 * l1m1, C2 * l10, C4 * l00 - C5 * l20),
    );
}

// An accumulator (27 coefficients, then the solid angle) as the result.
fn write_result(acc: array<f32, 28>) {
    var v = acc;
    for (var k = 0u; k < 9u; k++) {
        result.coeffs[k] = vec4<f32>(v[3u * k], v[3u * k + 1u], v[3u * k + 2u], 0.0);
    }
    result.solid_angle = vec4<f32>(v[27], 0.0, 0.0, 0.0);
    for (var c = 0u; c < 3u; c++) {
        result.irradiance[c] = channel_matrix(v, c);
    }
}

// The last partial becomes the result.
@compute @workgroup_size(1)
fn finish() {
    var v: array<f32, 28>;
    for (var q = 0u; q < NV; q++) {
        v[q] = partials_in[q];
    }
    write_result(v);
}

// Rotation of coefficients already on the GPU (a projector's result, or
// coefficients the page edited): the core's \`sh9::rotation::matrix\`, a 9x9
// block-diagonal matrix M in storage order (row i at m[3i .. 3i + 2], 12
// floats of which the first 9 are used: uniform arrays step by 16 bytes).
// L'_i = sum_j M[i][j] L_j per channel: the lighting turned by R, exact for
// l <= 2 (the closed form in \`sh9::rotation\`). The matrices are rebuilt
// from the rotated coefficients, so a shading pass that reads \`result\`
// relights with no readback.
struct Rotation {
    m: array<vec4<f32>, 27>,
}

@group(0) @binding(9) var<uniform> rot: Rotation;
@group(0) @binding(10) var<storage, read> sh_in: ShOut;

@compute @workgroup_size(1)
fn rotate() {
    var v: array<f32, 28>;
    for (var i = 0u; i < 9u; i++) {
        for (var j = 0u; j < 9u; j++) {
            let m = rot.m[3u * i + j / 4u][j % 4u];
            let l = sh_in.coeffs[j];
            v[3u * i] += m * l.r;
            v[3u * i + 1u] += m * l.g;
            v[3u * i + 2u] += m * l.b;
        }
    }
    v[27] = sh_in.solid_angle.x;
    write_result(v);
}
`,Ie=256,Z=352,ln=160,fn=28,dn=65535;function Le(n){const e=Math.min(Math.max(n,1),dn);return[e,Math.ceil(n/e)]}function Oe(n){const e=new Float64Array(27);for(let t=0;t<9;t++)for(let r=0;r<3;r++)e[3*t+r]=n[4*t+r];return e}class Ee{constructor(e,t){this.device=e,this.pipes=t;const r=e,o=()=>r.createBuffer({size:Z,usage:GPUBufferUsage.STORAGE|GPUBufferUsage.COPY_SRC|GPUBufferUsage.COPY_DST});this.projected=o(),this.edited=o(),this.lit=o(),this.rotUniform=r.createBuffer({size:432,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST});const i=a=>r.createBindGroup({layout:t.rotate.getBindGroupLayout(0),entries:[{binding:9,resource:{buffer:this.rotUniform}},{binding:10,resource:{buffer:a}},{binding:8,resource:{buffer:this.lit}}]});this.rotBinds={projected:i(this.projected),edited:i(this.edited)}}device;pipes;projected;edited;lit;rotUniform;rotBinds;static async create(e,t){const r=`// Constants from the sh9 core (basis: RH2001 eq. 3; c1..c5: eq. 12).
${t}
${un}`;e.pushErrorScope("validation");const o=e.createShaderModule({code:r,label:"project.wgsl"}),i=g=>e.createComputePipelineAsync({label:g,layout:"auto",compute:{module:o,entryPoint:g}}),[a,s,c,f,u]=await Promise.all(["project_latlong","project_cube","reduce","finish","rotate"].map(i)),l=await e.popErrorScope();if(l)throw new Error(`project.wgsl: ${l.message}`);return new Ee(e,{latlong:a,cube:s,reduce:c,finish:f,rotate:u})}async project(e){const t=this.device,r=e.shape==="cube"?6:1,o=e.width*e.height*r,i=[],a=(w,T=GPUBufferUsage.STORAGE)=>{const A=t.createBuffer({size:Math.max(16,w.byteLength),usage:T|GPUBufferUsage.COPY_DST});return w.byteLength&&t.queue.writeBuffer(A,0,w),i.push(A),A},s=w=>{const T=t.createBuffer({size:Math.max(1,w)*fn*4,usage:GPUBufferUsage.STORAGE});return i.push(T),T},c=(w,T,A,D)=>{const P=t.createBuffer({size:16,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST});return t.queue.writeBuffer(P,0,new Uint32Array([w,T,A,D])),i.push(P),P};await t.queue.onSubmittedWorkDone();const f=performance.now(),u=t.createTexture({size:[e.width,e.height,r],format:"rgba32float",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST});i.push(u),t.queue.writeTexture({texture:u},e.texels,{bytesPerRow:16*e.width,rowsPerImage:e.height},[e.width,e.height,r]);let l=Math.ceil(o/Ie),g=s(l);const[_,p]=Le(l),m=[];if(e.shape==="latlong"){const w=this.pipes.latlong;m.push({pipeline:w,groups:[_,p],bind:t.createBindGroup({layout:w.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:c(o,e.width,e.height,_)}},{binding:1,resource:u.createView({dimension:"2d"})},{binding:3,resource:{buffer:a(e.tableA)}},{binding:4,resource:{buffer:a(e.tableB)}},{binding:7,resource:{buffer:g}}]})})}else{const w=this.pipes.cube;m.push({pipeline:w,groups:[_,p],bind:t.createBindGroup({layout:w.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:c(o,e.width,e.width,_)}},{binding:2,resource:u.createView({dimension:"2d-array"})},{binding:5,resource:{buffer:a(e.tableA)}},{binding:7,resource:{buffer:g}}]})})}for(;l>1;){const w=l;l=Math.ceil(w/Ie);const T=s(l),[A,D]=Le(l),P=this.pipes.reduce;m.push({pipeline:P,groups:[A,D],bind:t.createBindGroup({layout:P.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:c(w,0,0,A)}},{binding:6,resource:{buffer:g}},{binding:7,resource:{buffer:T}}]})}),g=T}m.push({pipeline:this.pipes.finish,groups:[1,1],bind:t.createBindGroup({layout:this.pipes.finish.getBindGroupLayout(0),entries:[{binding:6,resource:{buffer:g}},{binding:8,resource:{buffer:this.projected}}]})}),t.pushErrorScope("validation");const v=t.createCommandEncoder({label:"sh9 projection"}),R=v.beginComputePass({label:"sh9 projection"});for(const w of m)R.setPipeline(w.pipeline),R.setBindGroup(0,w.bind),R.dispatchWorkgroups(w.groups[0],w.groups[1]);R.end(),t.queue.submit([v.finish()]),await t.queue.onSubmittedWorkDone();const b=performance.now()-f,x=await t.popErrorScope();for(const w of i)w.destroy();if(x)throw new Error(`GPU projection: ${x.message}`);return{ms:b}}setEdited(e){const t=new Float32Array(Z/4);for(let r=0;r<9;r++)for(let o=0;o<3;o++)t[4*r+o]=e[3*r+o];t[36]=4*Math.PI,this.device.queue.writeBuffer(this.edited,0,t)}encodeRotation(e,t,r){this.device.queue.writeBuffer(this.rotUniform,0,t);const o=e.beginComputePass({label:"sh9 rotation"});o.setPipeline(this.pipes.rotate),o.setBindGroup(0,this.rotBinds[r]),o.dispatchWorkgroups(1),o.end()}async read(e){const t=this.device,r=t.createBuffer({size:Z,usage:GPUBufferUsage.COPY_DST|GPUBufferUsage.MAP_READ}),o=t.createCommandEncoder();o.copyBufferToBuffer(this[e],0,r,0,Z),t.queue.submit([o.finish()]),await r.mapAsync(GPUMapMode.READ);const i=new Float32Array(r.getMappedRange().slice(0));return r.unmap(),r.destroy(),i}}class J{constructor(e){this.canvas=e}canvas;kind="webgpu";description="";onLost;device;context=null;ctx2d=null;busy=!1;pending=null;format;surface;bgDraw;bgCompute;sampler;white;env=null;parts=[];bgUniforms;bgParams;bgTex=null;bgBinds=null;depth=null;projector=null;projectorError="";gpuLitFrames=0;hasProjection=!1;static async create(e,t=!1,r){if(!("gpu"in navigator)||!navigator.gpu)throw new Error("this browser has no WebGPU (navigator.gpu is missing)");const o=await navigator.gpu.requestAdapter();if(!o)throw new Error("WebGPU is present but no adapter is available");const i=new J(e);i.device=await o.requestDevice();const a=o.info;if(i.description=[a?.vendor,a?.architecture,a?.description].filter(Boolean).join(" ")||"WebGPU adapter",i.device.lost.then(s=>i.onLost?.(`WebGPU device lost: ${s.message||s.reason}`)),i.device.addEventListener("uncapturederror",s=>i.onLost?.(`WebGPU error: ${s.error.message}`)),await i.init(t),r!==void 0)try{i.projector=await Ee.create(i.device,r)}catch(s){i.projectorError=s instanceof Error?s.message:String(s)}return i}async project(e){if(!this.projector)throw new Error(this.projectorError||"no GPU projector");this.hasProjection=!1;const{ms:t}=await this.projector.project(e);this.hasProjection=!0;const r=await this.projector.read("projected");return{ms:t,coeffs:Oe(r),solidAngle:r[36]}}forgetProjection(){this.hasProjection=!1}get canProject(){return this.projector!==null}get maxTextureDim(){return this.device.limits.maxTextureDimension2D}async readLit(){if(!this.projector)throw new Error("no GPU projector");return Oe(await this.projector.read("lit"))}async idle(){for(;this.busy;)await new Promise(e=>setTimeout(e,5))}async init(e){const t=this.device;if(e){if(this.format="rgba8unorm",this.ctx2d=this.canvas.getContext("2d"),!this.ctx2d)throw new Error("could not get a 2D canvas context for WebGPU readback");this.description+=" (readback display)"}else{const s=this.canvas.getContext("webgpu");if(!s)throw new Error("could not get a WebGPU canvas context");this.context=s,this.format=navigator.gpu.getPreferredCanvasFormat(),s.configure({device:t,format:this.format,alphaMode:"opaque"})}t.pushErrorScope("validation");const r=t.createShaderModule({code:sn,label:"sh9.wgsl"}),o=t.createShaderModule({code:cn,label:"background.wgsl"}),i=(s,c)=>({arrayStride:4*c,attributes:[{shaderLocation:s,offset:0,format:c===3?"float32x3":"float32x2"}]});this.surface=t.createRenderPipeline({label:"surface",layout:"auto",vertex:{module:r,entryPoint:"vs_main",buffers:[i(0,3),i(1,3),i(2,2)]},fragment:{module:r,entryPoint:"fs_main",targets:[{format:this.format}]},primitive:{topology:"triangle-list",cullMode:"none",frontFace:"ccw"},depthStencil:{format:"depth24plus",depthWriteEnabled:!0,depthCompare:"less"}}),this.bgDraw=t.createRenderPipeline({label:"background",layout:"auto",vertex:{module:r,entryPoint:"vs_background"},fragment:{module:r,entryPoint:"fs_background",targets:[{format:this.format}]},primitive:{topology:"triangle-list"},depthStencil:{format:"depth24plus",depthWriteEnabled:!1,depthCompare:"always"}}),this.bgCompute=t.createComputePipeline({label:"background lookup",layout:"auto",compute:{module:o,entryPoint:"cs_background"}});const a=await t.popErrorScope();if(a)throw new Error(`WebGPU pipeline creation failed: ${a.message}`);this.sampler=t.createSampler({magFilter:"linear",minFilter:"linear",addressModeU:"repeat",addressModeV:"repeat"}),this.white=this.rgba8Texture(new Uint8Array([255,255,255,255]),1,1),this.bgUniforms=t.createBuffer({size:K,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.bgParams=t.createBuffer({size:ye,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST}),this.setEnvironment(new Float32Array([0,0,0,1]),1,1)}rgba8Texture(e,t,r){const o=this.device.createTexture({size:[t,r],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST});return this.device.queue.writeTexture({texture:o},e,{bytesPerRow:4*t},[t,r]),o}setEnvironment(e,t,r){this.env?.destroy(),this.env=this.device.createTexture({size:[t,r],format:"rgba32float",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST}),this.device.queue.writeTexture({texture:this.env},e,{bytesPerRow:16*t},[t,r]),this.bgBinds=null}setMesh(e){for(const o of this.parts)[o.pos,o.nrm,o.uv,o.idx,o.uniforms].forEach(i=>i.destroy());const t=this.device,r=(o,i)=>{const a=t.createBuffer({size:Math.max(4,Math.ceil(o.byteLength/4)*4),usage:i|GPUBufferUsage.COPY_DST});return t.queue.writeBuffer(a,0,o),a};this.parts=e.parts.map(o=>{const i=t.createBuffer({size:K,usage:GPUBufferUsage.UNIFORM|GPUBufferUsage.COPY_DST});let a=this.white;o.texture&&(a=t.createTexture({size:[o.texture.width,o.texture.height],format:"rgba8unorm-srgb",usage:GPUTextureUsage.TEXTURE_BINDING|GPUTextureUsage.COPY_DST|GPUTextureUsage.RENDER_ATTACHMENT}),t.queue.copyExternalImageToTexture({source:o.texture},{texture:a},[o.texture.width,o.texture.height]));const s=t.createBindGroup({layout:this.surface.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:i}},{binding:1,resource:a.createView()},{binding:2,resource:this.sampler}]});return{pos:r(o.positions,GPUBufferUsage.VERTEX),nrm:r(o.normals,GPUBufferUsage.VERTEX),uv:r(o.uvs,GPUBufferUsage.VERTEX),idx:r(o.indices,GPUBufferUsage.INDEX),count:o.indices.length,uniforms:i,bind:s,baseColor:o.baseColor}})}ensureTargets(e,t){if(this.depth&&this.depth.width===e&&this.depth.height===t&&this.bgBinds)return;const r=this.device;(!this.depth||this.depth.width!==e||this.depth.height!==t)&&(this.depth?.destroy(),this.bgTex?.destroy(),this.depth=r.createTexture({size:[e,t],format:"depth24plus",usage:GPUTextureUsage.RENDER_ATTACHMENT}),this.bgTex=r.createTexture({size:[e,t],format:"rgba32float",usage:GPUTextureUsage.STORAGE_BINDING|GPUTextureUsage.TEXTURE_BINDING})),this.bgBinds={draw:r.createBindGroup({layout:this.bgDraw.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgUniforms}},{binding:3,resource:this.bgTex.createView()}]}),compute:r.createBindGroup({layout:this.bgCompute.getBindGroupLayout(0),entries:[{binding:0,resource:{buffer:this.bgParams}},{binding:1,resource:this.env.createView()},{binding:2,resource:this.bgTex.createView()}]})}}render(e){if(this.context){this.draw(e,this.context.getCurrentTexture().createView());return}this.pending=e,!this.busy&&(this.busy=!0,(async()=>{for(;this.pending;){const t=this.pending;this.pending=null;try{const r=await this.capture(t);this.ctx2d.putImageData(new ImageData(new Uint8ClampedArray(r.data),r.width,r.height),0,0)}catch(r){this.onLost?.(`WebGPU readback failed: ${r instanceof Error?r.message:r}`)}}this.busy=!1})())}async capture(e){const t=this.device,{width:r,height:o}=e,i=t.createTexture({size:[r,o],format:this.format,usage:GPUTextureUsage.RENDER_ATTACHMENT|GPUTextureUsage.COPY_SRC});this.draw(e,i.createView());const a=Math.ceil(4*r/256)*256,s=t.createBuffer({size:a*o,usage:GPUBufferUsage.COPY_DST|GPUBufferUsage.MAP_READ}),c=t.createCommandEncoder();c.copyTextureToBuffer({texture:i},{buffer:s,bytesPerRow:a},[r,o]),t.queue.submit([c.finish()]),await s.mapAsync(GPUMapMode.READ);const f=new Uint8Array(s.getMappedRange()),u=new Uint8Array(4*r*o),l=this.format.startsWith("bgra");for(let g=0;g<o;g++)for(let _=0;_<r;_++){const p=g*a+4*_,m=4*(g*r+_);u[m]=f[p+(l?2:0)],u[m+1]=f[p+1],u[m+2]=f[p+(l?0:2)],u[m+3]=f[p+3]}return s.unmap(),s.destroy(),i.destroy(),{width:r,height:o,data:u}}draw(e,t){const{width:r,height:o}=e;(this.canvas.width!==r||this.canvas.height!==o)&&(this.canvas.width=r,this.canvas.height=o),this.ensureTargets(r,o);const i=this.device,a=nt(e);for(const l of this.parts)i.queue.writeBuffer(l.uniforms,0,ie(e,l.baseColor,a));i.queue.writeBuffer(this.bgUniforms,0,ie(e,[1,1,1,1],xe)),i.queue.writeBuffer(this.bgParams,0,tt(e));const s=i.createCommandEncoder(),c=e.gpuLighting;if(c&&this.projector&&(c.source!=="projected"||this.hasProjection)){c.source!=="projected"&&this.projector.setEdited(c.source),this.projector.encodeRotation(s,c.rotation,c.source==="projected"?"projected":"edited");for(const l of this.parts)s.copyBufferToBuffer(this.projector.lit,ln,l.uniforms,tn,192);this.gpuLitFrames++}if(e.showBackground){const l=s.beginComputePass();l.setPipeline(this.bgCompute),l.setBindGroup(0,this.bgBinds.compute),l.dispatchWorkgroups(Math.ceil(r/8),Math.ceil(o/8)),l.end()}const f=e.clear.map(l=>Math.min(Math.max(l,0),1)),u=s.beginRenderPass({colorAttachments:[{view:t,loadOp:"clear",storeOp:"store",clearValue:{r:f[0],g:f[1],b:f[2],a:1}}],depthStencilAttachment:{view:this.depth.createView(),depthLoadOp:"clear",depthClearValue:1,depthStoreOp:"discard"}});e.showBackground&&(u.setPipeline(this.bgDraw),u.setBindGroup(0,this.bgBinds.draw),u.draw(3)),u.setPipeline(this.surface);for(const l of this.parts)u.setBindGroup(0,l.bind),u.setVertexBuffer(0,l.pos),u.setVertexBuffer(1,l.nrm),u.setVertexBuffer(2,l.uv),u.setIndexBuffer(l.idx,"uint32"),u.drawIndexed(l.count);u.end(),i.queue.submit([s.finish()])}}function hn(n){const e=new URLSearchParams(n).get("backend");return e==="webgpu"||e==="webgl2"?e:"auto"}function gn(n){return new URLSearchParams(n).get("present")==="readback"}async function _n(n,e,t=!1,r){if(e==="webgl2")return{renderer:new Ge(n),note:""};try{return{renderer:await J.create(n,t,r),note:""}}catch(o){if(e==="webgpu")throw new Error(`WebGPU was asked for (?backend=webgpu) but is not usable: ${o instanceof Error?o.message:o}`);const i=n.cloneNode(!1);return n.replaceWith(i),{renderer:new Ge(i),note:`WebGPU unavailable (${o instanceof Error?o.message:o}); using WebGL2`}}}function pn(n){const e=[1/0,1/0,1/0],t=[-1/0,-1/0,-1/0];for(const r of n)for(let o=0;o<r.positions.length;o+=3)for(let i=0;i<3;i++)e[i]=Math.min(e[i],r.positions[o+i]),t[i]=Math.max(t[i],r.positions[o+i]);return e[0]<=t[0]?{min:e,max:t}:{min:[-1,-1,-1],max:[1,1,1]}}const mn=1179937895,bn=1313821514,vn=5130562,wn={SCALAR:1,VEC2:2,VEC3:3,VEC4:4,MAT4:16},xn={5120:1,5121:1,5122:2,5123:2,5125:4,5126:4};function yn(n,e){const t=new DataView(n.buffer,n.byteOffset,n.byteLength);if(n.length>=12&&t.getUint32(0,!0)===mn){const a=t.getUint32(4,!0);if(a!==2)throw new Error(`${e}: glTF binary version ${a}, only version 2 is read`);const s=Math.min(t.getUint32(8,!0),n.length);let c=12,f=null,u=null;for(;c+8<=s;){const g=t.getUint32(c,!0),_=t.getUint32(c+4,!0),p=c+8;if(p+g>s)throw new Error(`${e}: GLB chunk runs past the end of the file`);const m=n.subarray(p,p+g);_===bn&&!f?f=Se(new TextDecoder().decode(m),e):_===vn&&!u&&(u=m),c=p+g+(4-g%4)%4}if(!f)throw new Error(`${e}: GLB file has no JSON chunk`);const l=(f.buffers??[]).map((g,_)=>{if(g.uri===void 0){if(!u)throw new Error(`${e}: buffer ${_} refers to a BIN chunk the file does not have`);return u}return be(g.uri,e,_)});return{json:f,buffers:l}}const r=new TextDecoder().decode(n);if(!r.trimStart().startsWith("{"))throw new Error(`${e}: neither a GLB file nor glTF JSON`);const o=Se(r,e),i=(o.buffers??[]).map((a,s)=>be(a.uri,e,s));return{json:o,buffers:i}}function Se(n,e){try{const t=JSON.parse(n);if(typeof t!="object"||t===null)throw new Error("not an object");return t}catch(t){throw new Error(`${e}: glTF JSON does not parse (${t.message})`)}}function be(n,e,t){if(typeof n!="string")throw new Error(`${e}: buffer ${t} has no data`);const r=/^data:[^;,]*;base64,(.*)$/s.exec(n);if(!r)throw new Error(`${e}: buffer ${t} is the external file '${n}'; drop a .glb (everything in one file) instead`);const o=atob(r[1]),i=new Uint8Array(o.length);for(let a=0;a<o.length;a++)i[a]=o.charCodeAt(a);return i}function ee(n,e,t,r){const o=n.json.accessors?.[e];if(!o)throw new Error(`${t}: accessor ${e} does not exist`);const i=wn[o.type],a=xn[o.componentType];if(!i||!a)throw new Error(`${t}: accessor ${e} has an unknown type ${o.type}/${o.componentType}`);if(r!==void 0&&i!==r)throw new Error(`${t}: accessor ${e} is ${o.type}, expected ${r} components`);const s=o.count,c=new Float64Array(s*i);if(o.bufferView===void 0)return{data:c,count:s,comps:i};if(o.sparse)throw new Error(`${t}: sparse accessors are not supported`);const f=n.json.bufferViews?.[o.bufferView];if(!f)throw new Error(`${t}: bufferView ${o.bufferView} does not exist`);const u=n.buffers[f.buffer];if(!u)throw new Error(`${t}: buffer ${f.buffer} does not exist`);const l=f.byteStride??i*a,g=(f.byteOffset??0)+(o.byteOffset??0),_=g+(s-1)*l+i*a;if(s>0&&(_>u.length||_>(f.byteOffset??0)+f.byteLength))throw new Error(`${t}: accessor ${e} reads past the end of its buffer`);const p=new DataView(u.buffer,u.byteOffset,u.byteLength),m=o.normalized===!0;for(let v=0;v<s;v++)for(let R=0;R<i;R++){const b=g+v*l+R*a;let x;switch(o.componentType){case 5126:x=p.getFloat32(b,!0);break;case 5125:x=p.getUint32(b,!0);break;case 5123:x=p.getUint16(b,!0),m&&(x/=65535);break;case 5122:x=p.getInt16(b,!0),m&&(x=Math.max(x/32767,-1));break;case 5121:x=p.getUint8(b),m&&(x/=255);break;default:x=p.getInt8(b),m&&(x=Math.max(x/127,-1));break}c[v*i+R]=x}return{data:c,count:s,comps:i}}const En=[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0,1];function Rn(n,e){const t=new Array(16).fill(0);for(let r=0;r<4;r++)for(let o=0;o<4;o++)for(let i=0;i<4;i++)t[4*r+o]+=n[4*i+o]*e[4*r+i];return t}function An(n){if(Array.isArray(n.matrix)&&n.matrix.length===16)return n.matrix.map(Number);const[e,t,r]=n.translation??[0,0,0],[o,i,a,s]=n.rotation??[0,0,0,1],[c,f,u]=n.scale??[1,1,1],l=[1-2*(i*i+a*a),2*(o*i+a*s),2*(o*a-i*s),2*(o*i-a*s),1-2*(o*o+a*a),2*(i*a+o*s),2*(o*a+i*s),2*(i*a-o*s),1-2*(o*o+i*i)];return[l[0]*c,l[1]*c,l[2]*c,0,l[3]*f,l[4]*f,l[5]*f,0,l[6]*u,l[7]*u,l[8]*u,0,e,t,r,1]}function Tn(n,e){const t=yn(n,e),r=t.json,o=[],i=(c,f,u)=>{const l=r.nodes?.[c];if(!l||u>64)return;const g=Rn(f,An(l));if(l.mesh!==void 0){const _=r.meshes?.[l.mesh];if(!_)throw new Error(`${e}: node ${c} refers to a missing mesh`);for(const p of _.primitives??[]){const m=Pn(t,p,g,e);m&&o.push(m)}}for(const _ of l.children??[])i(_,g,u+1)},s=r.scenes?.[r.scene??0]?.nodes??(r.nodes??[]).map((c,f)=>f);for(const c of s)i(c,En,0);if(o.length===0)throw new Error(`${e}: no triangle meshes found`);return{parts:o,doc:t}}function Pn(n,e,t,r){if((e.mode??4)!==4)return null;const i=e.attributes??{};if(i.POSITION===void 0)return null;const a=ee(n,i.POSITION,r,3),s=a.count;let c;if(e.indices!==void 0){const b=ee(n,e.indices,r,1);c=Uint32Array.from(b.data);for(const x of c)if(x>=s)throw new Error(`${r}: index ${x} is past the ${s} vertices`)}else c=Uint32Array.from({length:s-s%3},(b,x)=>x);const f=new Float32Array(3*s);for(let b=0;b<s;b++){const x=a.data[3*b],w=a.data[3*b+1],T=a.data[3*b+2];for(let A=0;A<3;A++)f[3*b+A]=t[A]*x+t[4+A]*w+t[8+A]*T+t[12+A]}let u;if(i.NORMAL!==void 0){const b=ee(n,i.NORMAL,r,3),x=Un(t);u=new Float32Array(3*s);for(let w=0;w<s;w++){const T=b.data[3*w],A=b.data[3*w+1],D=b.data[3*w+2],P=[0,1,2].map(fe=>x[fe][0]*T+x[fe][1]*A+x[fe][2]*D),le=Math.hypot(P[0],P[1],P[2])||1;u.set([P[0]/le,P[1]/le,P[2]/le],3*w)}}else u=Fn(f,c);if(Mn(t)<0)for(let b=0;b+2<c.length;b+=3)[c[b+1],c[b+2]]=[c[b+2],c[b+1]];const l=new Float32Array(2*s);if(i.TEXCOORD_0!==void 0){const b=ee(n,i.TEXCOORD_0,r,2);l.set(b.data)}const _=(e.material!==void 0?n.json.materials?.[e.material]:void 0)?.pbrMetallicRoughness??{},p=_.baseColorFactor??[1,1,1,1],m=[p[0],p[1],p[2],p[3]].map(Number);let v;const R=_.baseColorTexture?.index;return R!==void 0&&i.TEXCOORD_0!==void 0&&(v=n.json.textures?.[R]?.source),{positions:f,normals:u,uvs:l,indices:c,baseColor:m,image:v}}function Mn(n){return n[0]*(n[5]*n[10]-n[9]*n[6])-n[4]*(n[1]*n[10]-n[9]*n[2])+n[8]*(n[1]*n[6]-n[5]*n[2])}function Un(n){const e=[[n[0],n[4],n[8]],[n[1],n[5],n[9]],[n[2],n[6],n[10]]],t=(r,o)=>{const i=[0,1,2].filter(c=>c!==r),a=[0,1,2].filter(c=>c!==o),s=e[i[0]][a[0]]*e[i[1]][a[1]]-e[i[0]][a[1]]*e[i[1]][a[0]];return(r+o)%2?-s:s};return[0,1,2].map(r=>[0,1,2].map(o=>t(r,o)))}function Fn(n,e){const t=new Float32Array(n.length);for(let r=0;r+2<e.length;r+=3){const[o,i,a]=[e[r],e[r+1],e[r+2]],s=[0,1,2].map(u=>n[3*i+u]-n[3*o+u]),c=[0,1,2].map(u=>n[3*a+u]-n[3*o+u]),f=[s[1]*c[2]-s[2]*c[1],s[2]*c[0]-s[0]*c[2],s[0]*c[1]-s[1]*c[0]];for(const u of[o,i,a])for(let l=0;l<3;l++)t[3*u+l]+=f[l]}for(let r=0;r<t.length;r+=3){const o=Math.hypot(t[r],t[r+1],t[r+2])||1;t[r]/=o,t[r+1]/=o,t[r+2]/=o}return t}function Bn(n,e){const t=n.json.images?.[e];if(!t)return null;if(t.bufferView!==void 0){const r=n.json.bufferViews?.[t.bufferView],o=r&&n.buffers[r.buffer];if(!o)return null;const i=r.byteOffset??0;return{bytes:o.subarray(i,i+r.byteLength),mime:t.mimeType??"image/png"}}if(typeof t.uri=="string"&&t.uri.startsWith("data:")){const r=/^data:([^;,]*)/.exec(t.uri)?.[1]||"image/png";return{bytes:be(t.uri,"image",e),mime:r}}return null}async function Nn(n,e){const{parts:t,doc:r}=Tn(n,e),o=new Map;for(const i of t)if(i.image!==void 0){if(!o.has(i.image)){const a=Bn(r,i.image);let s=null;if(a&&typeof createImageBitmap=="function")try{s=await createImageBitmap(new Blob([a.bytes],{type:a.mime}),{colorSpaceConversion:"none",premultiplyAlpha:"none"})}catch{s=null}o.set(i.image,s)}i.texture=o.get(i.image)??null}return{name:e,parts:t,box:pn(t)}}function Gn(n){return!Number.isFinite(n)||n===0?"0":String(Number(n.toPrecision(7)))}function ae(n,e=3){return Number.isFinite(n)?String(Number(n.toPrecision(e))):String(n)}function se(n){return`${(100*n).toFixed(n<.01?2:1)}%`}const Ce=["red","green","blue"],Re=(n,e,t)=>.2126*n+.7152*e+.0722*t;class In{constructor(e,t,r){this.table=e,this.hooks=r;const o=e.tBodies[0];t.forEach((i,a)=>{const s=document.createElement("tr"),c=document.createElement("th");c.scope="row",c.textContent=i,s.appendChild(c);const f=[],u=[];for(let _=0;_<3;_++){const p=document.createElement("td");p.className=`ch ch${_}`;const m=document.createElement("input");m.type="range",m.setAttribute("aria-label",`${i} ${Ce[_]} slider`),m.dataset.i=String(a),m.dataset.ch=String(_);const v=document.createElement("input");v.type="number",v.step="any",v.className="coeff",v.setAttribute("aria-label",`${i} ${Ce[_]} value`),v.dataset.i=String(a),v.dataset.ch=String(_),m.addEventListener("input",()=>this.edit(a,_,Number(m.value))),v.addEventListener("change",()=>{const R=Number(v.value);if(v.value.trim()===""||!Number.isFinite(R)){v.setCustomValidity("enter a number"),v.reportValidity();return}v.setCustomValidity(""),this.edit(a,_,R)}),p.append(v,m),s.appendChild(p),f.push(m),u.push(v)}const l=document.createElement("td"),g=document.createElement("button");g.type="button",g.textContent="only",g.className="only",g.setAttribute("aria-pressed","false"),g.setAttribute("aria-label",`${i} only: set every other coefficient to zero`),g.addEventListener("click",()=>r.onOnly(a)),l.appendChild(g),s.appendChild(l),o.appendChild(s),this.sliders.push(f),this.numbers.push(u),this.only.push(g)})}table;hooks;sliders=[];numbers=[];only=[];range=1;mode="rgb";edit(e,t,r){this.hooks.onEdit(e,this.mode==="grey"?-1:t,r)}setMode(e){this.mode=e,this.table.classList.toggle("grey",e==="grey"),this.table.tHead.rows[0].cells[1].textContent=e==="grey"?"grey":"R"}setRange(e){this.range=e>0&&Number.isFinite(e)?e:1;for(const t of this.sliders)for(const r of t)r.min=String(-this.range),r.max=String(this.range),r.step=String(this.range/1e3)}show(e){for(let t=0;t<9;t++)for(let r=0;r<3;r++){const o=this.mode==="grey"?Re(e[3*t],e[3*t+1],e[3*t+2]):e[3*t+r],i=this.numbers[t][r];document.activeElement!==i&&(i.value=Gn(o)),i.dataset.value=String(o),this.sliders[t][r].value=String(o)}}setOnly(e){this.only.forEach((t,r)=>t.setAttribute("aria-pressed",String(r===e)))}}class Ln{constructor(e,t){this.formats=e,this.text=t,this.current=e[0].id;const r=document.getElementById("export-tabs");e.forEach((o,i)=>{const a=document.createElement("button");a.type="button",a.role="tab",a.id=`export-${o.id}`,a.textContent=o.label,a.addEventListener("click",()=>this.select(o.id)),a.addEventListener("keydown",f=>{const u=f.key==="ArrowRight"?1:f.key==="ArrowLeft"?-1:0;if(!u)return;const l=e[(i+u+e.length)%e.length].id;this.select(l),this.tabs.get(l).focus()});const s=document.createElement("button");s.type="button",s.className="copy-one",s.id=`copy-${o.id}`,s.textContent="copy",s.title=`Copy the ${o.label} export`,s.setAttribute("aria-label",`Copy the ${o.label} export`),s.addEventListener("click",()=>{this.copy(o.id)});const c=document.createElement("span");c.className="tab-group",c.append(a,s),r.appendChild(c),this.tabs.set(o.id,a)}),document.getElementById("copy").addEventListener("click",()=>{this.copy(this.current)}),this.select(this.current)}formats;text;current;tabs=new Map;select(e){this.current=e;for(const[t,r]of this.tabs)r.setAttribute("aria-selected",String(t===e)),r.tabIndex=t===e?0:-1;this.refresh()}refresh(){const e=document.getElementById("export-text");let t;try{t=this.text(this.current)}catch(r){t=`export failed: ${r instanceof Error?r.message:String(r)}`}e.value=t}async copy(e){e!==this.current&&this.select(e);const t=document.getElementById("export-text"),r=document.getElementById("copy-status"),o=this.formats.find(i=>i.id===e)?.label??e;try{await navigator.clipboard.writeText(t.value),r.textContent=`${o} copied`}catch{t.select();const i=document.execCommand("copy");r.textContent=i?`${o} copied`:"copy failed: select the text and press Ctrl+C"}}}function _e(n,e){document.getElementById(n).getContext("2d").putImageData(new ImageData(new Uint8ClampedArray(e),pe,me),0,0)}function On(n,e,t,r,o){if(_e("irr-sh",Fe(n,t/Math.PI,r)),e){_e("irr-exact",Fe(e,t/Math.PI,r));let i=0;for(const a of e)i=Math.max(i,a);_e("irr-err",At(n,e,o*i))}}const rt=()=>document.getElementById("error"),Sn=()=>document.getElementById("messages");function C(n){const e=rt();e.textContent=n,e.hidden=!1}function ot(){const n=rt();n.textContent="",n.hidden=!0}function Cn(n){Sn().replaceChildren(...n.map(t=>{const r=document.createElement("p");return r.className="warning",r.textContent=`warning: ${t}`,r}))}function Ae(n){return n instanceof Error?n.message:String(n)}function kn(n,e,t){const r=new Map;let o=0;const i=()=>e.pitchDeg=Math.max(-89,Math.min(89,e.pitchDeg)),a=()=>e.zoom=Math.max(.3,Math.min(5,e.zoom));n.addEventListener("pointerdown",c=>{n.setPointerCapture(c.pointerId),r.set(c.pointerId,{x:c.clientX,y:c.clientY})}),n.addEventListener("pointermove",c=>{const f=r.get(c.pointerId);if(f){if(r.size===2){const[u,l]=[...r.values()],g=Math.hypot(u.x-l.x,u.y-l.y);r.set(c.pointerId,{x:c.clientX,y:c.clientY});const[_,p]=[...r.values()],m=Math.hypot(_.x-p.x,_.y-p.y);o&&g>0&&(e.zoom*=g/m),o=m,a()}else e.yawDeg-=(c.clientX-f.x)*.4,e.pitchDeg+=(c.clientY-f.y)*.4,i(),r.set(c.pointerId,{x:c.clientX,y:c.clientY});t()}});const s=c=>{r.delete(c.pointerId),o=0};n.addEventListener("pointerup",s),n.addEventListener("pointercancel",s),n.addEventListener("wheel",c=>{c.preventDefault(),e.zoom*=Math.exp(c.deltaY*.001),a(),t()},{passive:!1}),n.addEventListener("keydown",c=>{const f=c.shiftKey?15:5;switch(c.key){case"ArrowLeft":e.yawDeg-=f;break;case"ArrowRight":e.yawDeg+=f;break;case"ArrowUp":e.pitchDeg+=f;break;case"ArrowDown":e.pitchDeg-=f;break;case"+":case"=":e.zoom/=1.1;break;case"-":case"_":e.zoom*=1.1;break;case"0":Object.assign(e,qe());break;default:return}c.preventDefault(),i(),a(),t()})}const Dn=["R","G","B"];class jn{constructor(e,t,r){this.set=e,this.get=t,this.rotation=r;const o=document.getElementById("window-panel");o.innerHTML=`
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
      </fieldset>`,this.note=document.getElementById("win-note"),this.family=document.getElementById("win-family"),this.cutoff=document.getElementById("win-cutoff"),document.getElementById("win-apply").addEventListener("click",()=>this.apply()),document.getElementById("win-auto").addEventListener("click",()=>this.auto())}set;get;rotation;warn=document.getElementById("ringing");note;family;cutoff;report(e,t,r){const o=Ct(e,t);this.note.textContent=`${r}: irradiance energy ${se(o[0])}, largest change ${se(o[2])} of the peak E`}apply(){const e=Number(this.cutoff.value);if(!(e>0)){this.note.textContent="the cutoff must be a positive number of bands";return}const t=this.get(),r=Ot(t,this.family.value,e);this.set(Float64Array.from(r)),this.report(t,r,`${this.family.value} window, cutoff ${e}`)}auto(){const e=this.get();try{const t=St(e,this.family.value),r=t[0];if(Number.isNaN(r)){this.note.textContent="E(n) is already >= 0 everywhere: no window needed";return}const o=Float64Array.from(t.subarray(1,28));this.cutoff.value=String(Number(r.toPrecision(4))),this.set(o),this.report(e,o,`${this.family.value} window, cutoff ${ae(r,4)} (mildest with E >= 0)`)}catch(t){this.note.textContent=t instanceof Error?t.message:String(t)}}update(e){const t=Ut(e),r=[0,1,2].filter(a=>t[4*a]<0);if(document.body.dataset.minIrradiance=String(Math.min(t[0],t[4],t[8])),r.length===0){this.warn.hidden=!0;return}const o=r.map(a=>`${Dn[a]} ${ae(t[4*a],4)} toward (${[1,2,3].map(s=>t[4*a+s].toFixed(2)).join(", ")})`);this.warn.hidden=!1;const i=this.rotation();this.warn.textContent=`The minimum irradiance is negative: ${o.join("; ")}${i.yaw||i.pitch?" (rotated frame)":""}. Nine coefficients ring below zero opposite a bright, small light; a window (below) trades a little sharpness for E ≥ 0.`}}const zn=[{id:"threejs",label:"three.js"},{id:"babylon",label:"Babylon.js"},{id:"gltf",label:"glTF"},{id:"json",label:"JSON"},{id:"glsl",label:"GLSL"},{id:"wgsl",label:"WGSL"}],E=n=>document.getElementById(n),h=new Jt;let B,it,at,H,ce=1,G=0,ve=0,U=null,ke=0;const we=new Map;function $n(n,e,t,r,o){return new Promise(i=>{const a=ce++;we.set(a,i),ue({type:"bench",id:a,bytes:n,name:e,width:t,height:r,runs:o},[n])})}function k(n){E("busy").hidden=!n,document.body.dataset.state=n?"loading":"ready"}function ue(n,e=[]){H.postMessage(n,e)}function st(){H=new Worker(new URL(""+new URL("worker-60igqH-9.js",import.meta.url).href,import.meta.url),{type:"module"}),H.onmessage=n=>Wn(n.data),H.onerror=n=>{C(`worker failed: ${n.message}`),k(!1)}}function Wn(n){switch(n.type){case"loaded":{if(n.id!==G)return;h.info=n.info,h.original=n.coeffs,h.coeffs=Float64Array.from(n.coeffs),h.exact=n.exact,h.exactFor={yaw:h.yaw,pitch:h.pitch},qn(n.id,n.gpu,n.gpuNote),U=null,B.setOnly(null),h.renderer.setEnvironment(n.background,2*Ue,Ue),Hn();const e=Math.max(Math.abs(n.coeffs[0]),Math.abs(n.coeffs[1]),Math.abs(n.coeffs[2]));B.setRange(1.5*e),Cn(n.info.warnings),ot();const t=n.info;E("map-info").textContent=`${t.name}: ${t.format}, ${t.width}x${t.height} ${t.layout}; projected in ${t.projectMs.toFixed(1)} ms (wasm, one thread); solid angle sum ${t.solidAngleSum.toFixed(6)} (4π = 12.566371)`,document.body.dataset.map=t.name,M(),k(!1);break}case"exact":if(n.id!==ve)return;h.exact=n.exact,h.exactFor={yaw:n.yaw,pitch:n.pitch},M();break;case"error":{n.id===G&&k(!1),C(n.message),/unreachable|RuntimeError/.test(n.message)&&(H.terminate(),st());break}case"bench":we.get(n.id)?.(n),we.delete(n.id);break}}function Q(){const n=h.renderer;return n instanceof J&&n.canProject?n:null}function Vn(n,e){let t=0,r=0;for(let o=0;o<27;o++)t+=(n[o]-e[o])**2,r+=e[o]**2;return Math.sqrt(t/r)}function qn(n,e,t){const r=Q();if(!r)return;h.gpuProjection=null,r.forgetProjection();const o=E("gpu-info");if(o.hidden=!1,document.body.dataset.projection="pending",!e){o.textContent=`not projected on the GPU: ${t??"no upload"}; the lighting uses the wasm projection above`,document.body.dataset.projection="wasm";return}o.textContent="projecting on the GPU…";const i=Float64Array.from(h.original);r.project(e).then(a=>{if(n!==G)return;h.gpuProjection=a;const s=Vn(a.coeffs,i),c=e.shape==="cube"?`6 x ${e.width}²`:`${e.width}x${e.height}`;o.textContent=`projected on the GPU too (WebGPU compute, sh9-render's project.wgsl, ${c}): ${a.ms.toFixed(1)} ms upload to completion; relative L2 from the table ${s.toExponential(1)}; the lighting and the rotation sliders use the GPU's coefficients.`,o.title=`GPU L_lm (R, G, B): ${Array.from({length:9},(f,u)=>`${Ke()[u]} ${[0,1,2].map(l=>ae(a.coeffs[3*u+l],7)).join(" ")}`).join("; ")}`,document.body.dataset.gpuCoeffs=JSON.stringify(Array.from(a.coeffs)),document.body.dataset.gpuProjectMs=String(a.ms),document.body.dataset.projection="gpu",h.requestFrame()},a=>{n===G&&(o.textContent=`the GPU projection failed (${Ae(a)}); the lighting uses the wasm projection above`,document.body.dataset.projection="wasm")})}function Hn(){const n=h.original,e=Re(n[0],n[1],n[2])/(2*Math.sqrt(Math.PI)),t=e>0?Math.round(10*Math.log2(.5/e))/10:0;h.exposureStops=Math.max(-10,Math.min(10,t)),E("exposure").value=String(h.exposureStops),E("exposure-out").textContent=h.exposureStops.toFixed(1)}function M(){h.lightingChanged(),B.show(h.coeffs);const n={linear:0,reinhard:1,aces:2}[h.tonemap],e=h.exactFor.yaw===h.yaw&&h.exactFor.pitch===h.pitch;On(h.shMap,h.exact,h.exposure,n,.1);const t=h.stats;E("irr-stats").textContent=h.exact?`nine-term vs exact: mean |ΔE| = ${se(t.mean)}, max = ${se(t.max)} of the total intensity Φ (as sh9 compare)${e?"":" (exact map updating…)"}`:"",at.update(h.effective),it.refresh(),document.body.dataset.revision=String(Number(document.body.dataset.revision??0)+1)}function Xn(){clearTimeout(ke),ke=window.setTimeout(()=>{ve=ce++,ue({type:"exact",id:ve,yaw:h.yaw,pitch:h.pitch})},120)}async function De(n){const e=n.name;try{const t=await n.arrayBuffer();if(/\.(glb|gltf)$/i.test(e)){const r=await Nn(new Uint8Array(t),e);h.meshes.mesh=r;const o=E("object").querySelector("option[value=mesh]");o.disabled=!1,o.textContent=`mesh: ${e}`,E("object").value="mesh",h.setObject("mesh"),ot();return}Te(t,e)}catch(t){C(Ae(t))}}let re=null;function Te(n,e){re={bytes:n.slice(0),name:e},k(!0),G=ce++;const t=E("layout").value||void 0,r=E("sanitize").checked,o=Number(E("max-pixels").value),i=Number.isFinite(o)&&o>=1?o:void 0;ue({type:"load",id:G,bytes:n,name:e,layout:t,sanitize:r,maxPixels:i,yaw:h.yaw,pitch:h.pitch,gpuMaxDim:Q()?.maxTextureDim},[n])}function Yn(n,e,t){for(const r of e<0?[0,1,2]:[e])h.coeffs[3*n+r]=t;M()}function Kn(n){if(U&&U.i===n)h.coeffs=U.coeffs,U=null,B.setOnly(null);else{const e=U?U.coeffs:Float64Array.from(h.coeffs);U={i:n,coeffs:e},h.coeffs=new Float64Array(27);for(let t=0;t<3;t++)h.coeffs[3*n+t]=e[3*n+t];B.setOnly(n)}M()}function Jn(){const n=e=>E(e);n("file").addEventListener("change",()=>{const e=n("file").files?.[0];e&&De(e),n("file").value=""}),document.addEventListener("dragover",e=>{e.preventDefault(),document.body.classList.add("dragging")}),document.addEventListener("dragleave",()=>document.body.classList.remove("dragging")),document.addEventListener("drop",e=>{e.preventDefault(),document.body.classList.remove("dragging");const t=e.dataTransfer?.files?.[0];t&&De(t)});for(const e of["layout","sanitize","max-pixels"])E(e).addEventListener("change",()=>{re&&Te(re.bytes,re.name)});n("exposure").addEventListener("input",()=>{h.exposureStops=Number(n("exposure").value),E("exposure-out").textContent=h.exposureStops.toFixed(1),M()}),E("tonemap").addEventListener("change",()=>{h.tonemap=E("tonemap").value,M()});for(const e of["yaw","pitch"])n(e).addEventListener("input",()=>{h[e]=Number(n(e).value),E(`${e}-out`).textContent=`${h[e]}°`,M(),Xn()});n("background").addEventListener("change",()=>{h.showBackground=n("background").checked,h.requestFrame()}),E("object").addEventListener("change",()=>h.setObject(E("object").value)),E("reset-view").addEventListener("click",()=>{Object.assign(h.orbit,{yawDeg:0,pitchDeg:0,zoom:1}),h.requestFrame()}),E("reset").addEventListener("click",()=>{h.coeffs=Float64Array.from(h.original),U=null,B.setOnly(null),M()}),E("zero").addEventListener("click",()=>{h.coeffs=new Float64Array(27),U=null,B.setOnly(null),M()});for(const e of document.querySelectorAll("input[name=mode]"))e.addEventListener("change",()=>{const t=e.value;if(t==="grey")for(let r=0;r<9;r++){const o=Re(h.coeffs[3*r],h.coeffs[3*r+1],h.coeffs[3*r+2]);h.coeffs.fill(o,3*r,3*r+3)}B.setMode(t),M()});new ResizeObserver(()=>h.requestFrame()).observe(h.canvas())}async function Qn(){try{const n=await fetch("api/probe");if(n.status===200){const e=decodeURIComponent(n.headers.get("x-sh9-name")??"probe");Te(await n.arrayBuffer(),e);return}}catch{}k(!0),G=ce++,ue({type:"embedded",id:G,yaw:h.yaw,pitch:h.pitch,gpuMaxDim:Q()?.maxTextureDim})}async function Zn(){k(!0),await Kt(),E("version").textContent=Lt(),B=new In(E("coeff-table"),Ke(),{onEdit:Yn,onOnly:Kn}),at=new jn(t=>{h.coeffs=t,M()},()=>h.coeffs,()=>({yaw:h.yaw,pitch:h.pitch})),it=new Ln(zn,t=>Pt(t,h.effective,h.info?.name??"sh9 viewer",er()));const{renderer:n,note:e}=await _n(h.canvas(),hn(location.search),gn(location.search),Ft());h.setRenderer(n),h.gpuLighting=Q()!==null,n instanceof J&&n.projectorError&&C(`the GPU projector could not be built: ${n.projectorError}`),n.onLost=t=>C(t),document.body.dataset.backend=n.kind,E("status").textContent=`${n.kind==="webgpu"?"WebGPU":"WebGL2"} — ${n.description}${e?` — ${e}`:""}`,kn(h.canvas(),h.orbit,()=>h.requestFrame()),Jn(),st(),await Qn()}function er(){const n=[];return h.coeffs.some((t,r)=>t!==h.original[r])&&n.push("coefficients edited in the sh9 viewer"),(h.yaw||h.pitch)&&n.push(`environment rotated: yaw ${h.yaw} deg about +y, then pitch ${h.pitch} deg about +x (R = Ry(yaw) Rx(pitch))`),n}Zn().catch(n=>{C(`the viewer could not start: ${Ae(n)}`),document.body.dataset.state="failed"});async function tr(){const n=await h.renderer.capture(h.frame());let e="";for(let t=0;t<n.data.length;t+=32768)e+=String.fromCharCode(...n.data.subarray(t,t+32768));return{width:n.width,height:n.height,rgba:btoa(e)}}async function nr(){const n=Q();return n?(await n.idle(),{coeffs:Array.from(await n.readLit()),frames:n.gpuLitFrames}):null}window.sh9={app:h,fmtShort:ae,bench:$n,capture:tr,gpuLit:nr,idle:()=>h.renderer.idle()};
