// A small PNG decoder (8-bit grey, grey+alpha, RGB, RGBA and 1/2/4-bit grey;
// no interlace) so the tests can read screenshots and the app's map pictures
// without another dependency. decodePng(buffer) → { width, height, rgba }.

import { inflateSync } from 'node:zlib';

const SIGNATURE = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
const CHANNELS = { 0: 1, 2: 3, 4: 2, 6: 4 };

function paeth(a, b, c) {
  const p = a + b - c;
  const pa = Math.abs(p - a);
  const pb = Math.abs(p - b);
  const pc = Math.abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

/** Decodes a PNG into 8-bit RGBA. Throws on what it does not support. */
export function decodePng(buf) {
  if (!buf.subarray(0, 8).equals(SIGNATURE)) throw new Error('not a PNG');
  let off = 8;
  let header;
  const idat = [];
  while (off < buf.length) {
    const len = buf.readUInt32BE(off);
    const type = buf.toString('latin1', off + 4, off + 8);
    const data = buf.subarray(off + 8, off + 8 + len);
    if (type === 'IHDR') {
      header = {
        width: data.readUInt32BE(0),
        height: data.readUInt32BE(4),
        depth: data[8],
        colour: data[9],
        interlace: data[12],
      };
    } else if (type === 'IDAT') {
      idat.push(data);
    } else if (type === 'IEND') {
      break;
    }
    off += 12 + len;
  }
  if (!header) throw new Error('PNG without IHDR');
  const { width, height, depth, colour, interlace } = header;
  const channels = CHANNELS[colour];
  if (!channels || interlace !== 0 || (depth !== 8 && !(colour === 0 && depth < 8))) {
    throw new Error(`unsupported PNG (colour type ${colour}, depth ${depth}, interlace ${interlace})`);
  }
  const raw = inflateSync(Buffer.concat(idat));
  const bpp = Math.max(1, (channels * depth) / 8);
  const stride = Math.ceil((width * channels * depth) / 8);
  const lines = Buffer.alloc(stride * height);
  let prev = Buffer.alloc(stride);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const src = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const line = lines.subarray(y * stride, (y + 1) * stride);
    for (let i = 0; i < stride; i++) {
      const a = i >= bpp ? line[i - bpp] : 0;
      const b = prev[i];
      const c = i >= bpp ? prev[i - bpp] : 0;
      const pred = [0, a, b, (a + b) >> 1, paeth(a, b, c)][filter];
      if (pred === undefined) throw new Error(`bad PNG filter ${filter}`);
      line[i] = (src[i] + pred) & 0xff;
    }
    prev = line;
  }
  const rgba = Buffer.alloc(width * height * 4);
  for (let y = 0; y < height; y++) {
    const line = lines.subarray(y * stride, (y + 1) * stride);
    for (let x = 0; x < width; x++) {
      const o = (y * width + x) * 4;
      if (depth < 8) {
        const perByte = 8 / depth;
        const v = (line[Math.floor(x / perByte)] >> ((perByte - 1 - (x % perByte)) * depth)) & ((1 << depth) - 1);
        const g = Math.round((v * 255) / ((1 << depth) - 1));
        rgba.set([g, g, g, 255], o);
        continue;
      }
      const p = x * channels;
      if (colour === 0) rgba.set([line[p], line[p], line[p], 255], o);
      else if (colour === 4) rgba.set([line[p], line[p], line[p], line[p + 1]], o);
      else if (colour === 2) rgba.set([line[p], line[p + 1], line[p + 2], 255], o);
      else rgba.set([line[p], line[p + 1], line[p + 2], line[p + 3]], o);
    }
  }
  return { width, height, rgba };
}

/** The RGBA of pixel (x, y). */
export function pixel(img, x, y) {
  const o = (y * img.width + x) * 4;
  return [img.rgba[o], img.rgba[o + 1], img.rgba[o + 2], img.rgba[o + 3]];
}

/** How many distinct colours the picture has (a blank canvas has one). */
export function distinctColours(img, limit = 1000) {
  const seen = new Set();
  for (let o = 0; o < img.rgba.length && seen.size < limit; o += 4) {
    seen.add(img.rgba.readUInt32BE(o));
  }
  return seen.size;
}
