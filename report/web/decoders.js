// XsDecode: the Xenos render-target decoders of xenoscope in JavaScript, bit for bit equal to the C++
// (tests/report/report_decoders_test.cpp checks every 8-, 10- and 16-bit code and a dense 32-bit sample).
// Every result is a binary32 value (Math.fround). One division of two small integers computed in binary64 and
// then rounded to binary32 equals the correctly rounded binary32 quotient (double rounding is innocuous for
// +, -, *, / when 53 >= 2 * 24 + 2), so "n / d in binary32" is written Math.fround(n / d).
"use strict";
const XsDecode = (() => {
  const fr = Math.fround;
  const f32 = new Float32Array(1);
  const u32 = new Uint32Array(f32.buffer);
  const fromBits = (bits) => { u32[0] = bits >>> 0; return f32[0]; };
  const bitsOf = (value) => { f32[0] = value; return u32[0]; };
  const mask = (bits) => (bits >= 32 ? 0xffffffff : 2 ** bits - 1);

  // xenos_formats/unorm.h DecodeUnormF32Div: n / (2^bits - 1), correctly rounded.
  const unorm = (code, bits) => fr((code & mask(bits)) / mask(bits));
  // xenos_formats/pwl_gamma.h PwlGammaToLinear10 (Valve source-sdk-2013 X360GammaToLinear's pieces).
  const pwlToLinear10 = (code) => {
    const g = code & 0xff;
    if (g < 64) return g;
    if (g < 96) return 2 * g - 64;
    if (g < 192) { const b = 4 * g - 256; return b + Math.floor(b / 256); }
    const b = 8 * g - 1024;
    return b + Math.floor(b / 128);
  };
  // DecodePwlGammaToLinearF32: Lq / 1023, correctly rounded.
  const pwlGamma8 = (code) => fr(pwlToLinear10(code) / 1023);
  // xenos_formats/float7e3.h Float7e3::ToFloat: e == 0 -> m / 512, else 2^(e-3) (1 + m/128) (Xenia
  // DxbcShaderTranslator::Float7e3To32: mantissa at binary32 bit 16).
  const float7e3 = (code) => {
    const e = (code >>> 7) & 7, m = code & 0x7f;
    return e === 0 ? m / 512 : fromBits(((e + 124) << 23) | (m << 16));
  };
  // xenos_formats/xenos_half.h XenosHalf::ToFloat: not IEEE half, exponent 31 is an ordinary binade.
  const xenosHalf = (code) => {
    const sign = (code & 0x8000) << 16, e = (code >>> 10) & 0x1f, m = code & 0x3ff;
    if (e === 0) return fromBits((bitsOf(m / 16777216) | sign) >>> 0);
    return fromBits((sign | ((e + 112) << 23) | (m << 13)) >>> 0);
  };
  // xenos_formats/fixed16.h Fixed16::ToFloat: two's complement n, n * 32 / 32767 correctly rounded.
  const fixed16 = (code) => fr((((code << 16) >> 16) * 32) / 32767);
  const float32 = (code) => fromBits(code);

  const channelDecoders = {
    none: () => 0, unorm, pwl_gamma8: pwlGamma8, float7e3, fixed16, xenos_half: xenosHalf, float32,
  };
  // rt_pixel_codec.h DecodeChannel / DecodePixel over a format's channel layout (format_traits.h, carried in
  // the raw index): missing colour channels decode as 0, a missing alpha as 1.
  const decodeChannel = (kind, bits, code) => channelDecoders[kind](code, bits);
  const decodePixel = (channels, lo, hi, out) => {
    out[0] = 0; out[1] = 0; out[2] = 0; out[3] = 1;
    for (let i = 0; i < 4; ++i) {
      const c = channels[i];
      if (c.kind === "none") continue;
      const word = c.word === 0 ? lo : hi;
      out[i] = channelDecoders[c.kind](((word >>> c.shift) & mask(c.bits)) >>> 0, c.bits);
    }
    return out;
  };
  // raster/surface_image.cpp DecodeSamplesAveraged: binary32 sum in sample order, times 1 / samples.
  const decodeAveraged = (target, words, pixel, out) => {
    const s = target.samples, wps = target.words_per_sample;
    const weight = fr(1 / s);
    const v = [0, 0, 0, 0];
    let r = 0, g = 0, b = 0, a = 0;
    for (let k = 0; k < s; ++k) {
      const at = (pixel * s + k) * wps;
      decodePixel(target.channels, words[at], wps > 1 ? words[at + 1] : 0, v);
      r = fr(r + v[0]); g = fr(g + v[1]); b = fr(b + v[2]); a = fr(a + v[3]);
    }
    out[0] = fr(r * weight); out[1] = fr(g * weight); out[2] = fr(b * weight); out[3] = fr(a * weight);
    return out;
  };
  // frame/resolve_pass.cpp: the frame resolves the 16bit scheme's k_16_16_16_16 (fixed16, −32..32) target to
  // the UNORM16 k_16_16_16_16 texture with exponent bias −5 and reads it back ×32 (docs/frame.md "Resolve
  // destinations"): raster/resolve.cpp scales by 2^−5 (exact), xenos_formats/unorm.h EncodeUnormF32MulAddTrunc
  // (saturate, NaN → 0, × 65535 then + 0.5 in binary32, truncate) and DecodeUnormF32Div (code / 65535). Every
  // other scheme's destination holds its values exactly at one sample per pixel, so this is the only step.
  const resolveForFrame = (target, out) => {
    if (target.format !== "16_16_16_16") return out;
    for (let i = 0; i < 4; ++i) {
      const biased = fr(out[i] * fr(1 / 32));
      const sat = biased > 0 ? Math.min(biased, 1) : 0;
      const code = Math.trunc(fr(fr(sat * 65535) + 0.5));
      out[i] = fr(fr(fr(code) / 65535) * 32);
    }
    return out;
  };
  // xenos_formats/hdr_scheme.cpp ReconstructRadiance (dual: max(RT0, RT1 * M), H3SRC render_target.fx
  // convert_from_render_targets; "ldr_below_white" takes RT0 where it is below 1), and the fp32 reference's
  // two k_32_32_FLOAT targets (frame/frame.cpp: R, G in rt0, B in rt1).
  const reconstruct = (scheme, d0, d1, out) => {
    if (scheme.kind === "fp32") { out[0] = d0[0]; out[1] = d0[1]; out[2] = d1[0]; return out; }
    if (scheme.kind !== "dual") { out[0] = d0[0]; out[1] = d0[1]; out[2] = d0[2]; return out; }
    const m = 2 ** scheme.multiplier_log2;
    for (let i = 0; i < 3; ++i) {
      const ldr = scheme.rt0_gamma2 ? fr(d0[i] * d0[i]) : d0[i];
      const dark = fr((scheme.rt1_gamma2 ? fr(d1[i] * d1[i]) : d1[i]) * m);
      if (scheme.reconstruction === "ldr_below_white" && d0[i] < 1) { out[i] = ldr; continue; }
      out[i] = ldr > dark ? ldr : dark;
    }
    return out;
  };

  // --- display transforms ----------------------------------------------------------------------------------
  // shaders_cpp/tone_curve.h kHaloToneCurve and ApplyToneCurve ([H3SRC] final_composite_base.hlsl; the
  // derivation f(W) = 1, f'(W) = 0 is docs/evidence/halo3.md §1.7): x' = min(x, W), x' (a + x' (q + x' b)).
  const tone = { w: fr(1.4938015821857216), a: fr(1.0041494251232543), q: 0, b: fr(-0.15) };
  const toneCurve = (x) => {
    const xc = x < tone.w ? x : tone.w;
    return fr(xc * fr(tone.a + fr(xc * fr(tone.q + fr(xc * tone.b)))));
  };
  // shaders_cpp/tone_curve.h ApplyCompositeColor with the frame's defaults (identity hue/saturation matrix as
  // glm's mat4x3 * vec4(rgb, 1), contrast power 1), then ApplyToneCurve; bloom is not applied here.
  const compositeColor = (r, g, b, out) => {
    const mr = fr(fr(fr(fr(r) + fr(0 * g)) + fr(0 * b)) + 0);
    const mg = fr(fr(fr(fr(0 * r) + g) + fr(0 * b)) + 0);
    const mb = fr(fr(fr(fr(0 * r) + fr(0 * g)) + b) + 0);
    let cr = mr, cg = mg, cb = mb;
    const mean = fr(fr(fr(mr + mg) + mb) / 3);
    if (mean > 0) {
      const k = fr(fr(Math.pow(mean, 1)) / mean);
      cr = fr(mr * k); cg = fr(mg * k); cb = fr(mb * k);
    }
    out[0] = toneCurve(cr); out[1] = toneCurve(cg); out[2] = toneCurve(cb);
    return out;
  };
  // xenos_formats/pwl_gamma.h EncodeLinearToPwlGammaF32: x = sat(v) * 1023 in binary32 (NaN -> 0), then the
  // truncating pieces of X360LinearToGamma.
  const encodePwlGamma = (v) => {
    const s = v > 0 ? (v < 1 ? v : 1) : 0;
    const x = fr(s * 1023);
    if (x < 64) return Math.trunc(x);
    if (x < 128) return 32 + Math.trunc(x * 0.5);
    if (x < 512) return 64 + Math.trunc(x * 0.25);
    return 128 + Math.trunc(x * 0.125);
  };
  // The frame's display code for an exposed colour: composite + tone curve + PWL gamma (frame/frame.cpp).
  const haloDisplay = (r, g, b, out) => {
    compositeColor(r, g, b, out);
    out[0] = encodePwlGamma(out[0]); out[1] = encodePwlGamma(out[1]); out[2] = encodePwlGamma(out[2]);
    return out;
  };
  // IEC 61966-2-1 sRGB of the clipped linear value, rounded to nearest (shaders_cpp EncodeSrgb; Math.pow may
  // differ from libm's powf in the last place, so this one is not claimed bit-exact).
  const srgbCode = (v) => {
    const x = v > 0 ? (v < 1 ? v : 1) : 0;
    const e = x <= 0.0031308 ? 12.92 * x : 1.055 * Math.pow(x, 1 / 2.4) - 0.055;
    return Math.min(255, Math.trunc(e * 255 + 0.5));
  };
  return {
    fromBits, bitsOf, unorm, pwlToLinear10, pwlGamma8, float7e3, xenosHalf, fixed16, float32, decodeChannel,
    decodePixel, decodeAveraged, resolveForFrame, reconstruct, toneCurve, compositeColor, encodePwlGamma, haloDisplay, srgbCode,
  };
})();
