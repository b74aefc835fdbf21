//! Our own GeoTIFF strip/tile decoder for what the `tiff` crate (0.9) does not decode: ZSTD
//! compression (pure-Rust `ruzstd`), several bands (chunky or planar; one band is kept), and
//! the horizontal-differencing predictor on floating-point samples. References: TIFF 6.0
//! §§13–14 (strips, tiles, LZW, Predictor = 2, PlanarConfiguration), Adobe Photoshop TIFF
//! Technical Note 3 (Predictor = 3, floating point: byte planes, MSB first, byte differencing),
//! and GDAL/libtiff's `tif_zstd.c` (one ZSTD frame per strip or tile; Compression = 50000).
//!
//! Everything is bounded before allocating: the raster size by [`crate::ReadLimits`] (checked
//! by the caller), every chunk inside the file, and every decompressed chunk at most its
//! declared size.

use std::io::Read;
use std::path::Path;

use crate::error::DemError;

/// What the decoder needs from the TIFF tags.
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub width: usize,
    pub height: usize,
    pub samples_per_pixel: usize,
    /// Bits per sample (8, 16, 32, 64; the same for every sample).
    pub bits: usize,
    /// SampleFormat: 1 unsigned, 2 signed, 3 IEEE float.
    pub sample_format: u16,
    /// PlanarConfiguration: 1 chunky (interleaved), 2 planar.
    pub planar: u16,
    pub compression: u16,
    pub predictor: u16,
    pub big_endian: bool,
    /// Tile size, or `None` for strips (then `rows_per_strip`).
    pub tile: Option<(usize, usize)>,
    pub rows_per_strip: usize,
    pub offsets: Vec<u64>,
    pub counts: Vec<u64>,
}

/// True when this decoder is needed (the `tiff` crate would refuse the file).
pub(crate) fn needed(spp: u64, compression: u64, predictor: u64, sample_format: u64) -> bool {
    spp > 1 || compression == 50000 || (predictor == 2 && sample_format == 3)
}

impl Layout {
    fn bytes_per_sample(&self) -> usize {
        self.bits / 8
    }

    /// Decodes band `band` (0-based) as f32 heights, row-major, row 0 north.
    /// `read_at(offset, buf)` fills `buf` from the file at `offset`.
    pub(crate) fn read_band(
        &self,
        mut read_at: impl FnMut(u64, &mut [u8]) -> std::io::Result<()>,
        path: &Path,
        band: usize,
    ) -> Result<Vec<f32>, DemError> {
        let spp = self.samples_per_pixel;
        let bps = self.bytes_per_sample();
        let (cw, ch, across) = match self.tile {
            Some((tw, th)) => (tw, th, self.width.div_ceil(tw)),
            None => (self.width, self.rows_per_strip.max(1), 1),
        };
        let down = self.height.div_ceil(ch);
        let per_band = across * down;
        let chunk_spp = if self.planar == 2 { 1 } else { spp };
        let expected = if self.planar == 2 {
            per_band * spp
        } else {
            per_band
        };
        if self.offsets.len() < expected || self.counts.len() < expected {
            return Err(DemError::format(
                path,
                format!("{} strip/tile offsets", self.offsets.len()),
                format!("{expected} for {across} x {down} chunks and {spp} band(s)"),
            ));
        }
        let mut out = vec![0f32; self.width * self.height];
        let mut buf = Vec::new();
        for cy in 0..down {
            for cx in 0..across {
                let idx = if self.planar == 2 {
                    band * per_band + cy * across + cx
                } else {
                    cy * across + cx
                };
                // A strip at the bottom may hold fewer rows; a tile is always full size.
                let rows_here = if self.tile.is_some() {
                    ch
                } else {
                    ch.min(self.height - cy * ch)
                };
                let row_bytes = cw * chunk_spp * bps;
                let want = rows_here * row_bytes;
                let (off, count) = (self.offsets[idx], self.counts[idx]);
                buf.resize(usize::try_from(count).unwrap_or(usize::MAX).min(1 << 31), 0);
                read_at(off, &mut buf).map_err(|source| DemError::Io {
                    path: path.into(),
                    source,
                })?;
                let mut data = self.decompress(&buf, want, path, idx)?;
                if data.len() < want {
                    return Err(DemError::format(
                        path,
                        format!("chunk {idx} decodes to {} bytes", data.len()),
                        format!("{want} bytes"),
                    ));
                }
                data.truncate(want);
                for row in data.chunks_exact_mut(row_bytes) {
                    self.unpredict(row, cw, chunk_spp, path)?;
                }
                let s = if self.planar == 2 { 0 } else { band };
                for rr in 0..rows_here {
                    let y = cy * ch + rr;
                    if y >= self.height {
                        break;
                    }
                    for cc in 0..cw {
                        let x = cx * cw + cc;
                        if x >= self.width {
                            break;
                        }
                        let at = rr * row_bytes + (cc * chunk_spp + s) * bps;
                        out[y * self.width + x] = self.sample(&data[at..at + bps]);
                    }
                }
            }
        }
        Ok(out)
    }

    fn decompress(
        &self,
        src: &[u8],
        want: usize,
        path: &Path,
        idx: usize,
    ) -> Result<Vec<u8>, DemError> {
        let bad = |what: String| {
            DemError::format(
                path,
                format!("chunk {idx}: {what}"),
                "a valid compressed strip or tile",
            )
        };
        // Never more than the declared chunk size (plus one byte to detect excess).
        let cap = (want as u64).saturating_add(1);
        match self.compression {
            1 => Ok(src.to_vec()),
            5 => {
                // Into a buffer of the declared size: a corrupt stream cannot grow it.
                let mut d = weezl::decode::Decoder::with_tiff_size_switch(weezl::BitOrder::Msb, 8);
                // One 9-bit code yields at most 4094 bytes: never allocate beyond what the
                // stored bytes can produce.
                let room = want.min(src.len().saturating_mul(3641).saturating_add(64));
                let mut out = vec![0u8; room];
                let (mut inp, mut filled) = (src, 0usize);
                while filled < room {
                    let r = d.decode_bytes(inp, &mut out[filled..]);
                    inp = &inp[r.consumed_in..];
                    filled += r.consumed_out;
                    match r.status {
                        Ok(weezl::LzwStatus::Ok) if r.consumed_in + r.consumed_out > 0 => {}
                        Ok(_) => break,
                        Err(e) => return Err(bad(format!("LZW: {e}"))),
                    }
                }
                out.truncate(filled);
                Ok(out)
            }
            8 | 32946 => {
                // Grown as data arrives (a corrupt header cannot reserve memory up front).
                let mut out = Vec::new();
                flate2::read::ZlibDecoder::new(src)
                    .take(cap)
                    .read_to_end(&mut out)
                    .map_err(|e| bad(format!("DEFLATE: {e}")))?;
                Ok(out)
            }
            32773 => packbits(src, want).ok_or_else(|| bad("PackBits run past the end".into())),
            50000 => {
                let mut out = Vec::new();
                let dec = ruzstd::decoding::StreamingDecoder::new(src)
                    .map_err(|e| bad(format!("ZSTD: {e}")))?;
                dec.take(cap)
                    .read_to_end(&mut out)
                    .map_err(|e| bad(format!("ZSTD: {e}")))?;
                Ok(out)
            }
            c => Err(DemError::Unsupported {
                path: path.into(),
                what: format!("Compression = {c}"),
                supported: "uncompressed, LZW, DEFLATE, PackBits, ZSTD".into(),
            }),
        }
    }

    /// Undoes the predictor on one row of `n` pixels × `spp` samples.
    fn unpredict(&self, row: &mut [u8], n: usize, spp: usize, path: &Path) -> Result<(), DemError> {
        let bps = self.bytes_per_sample();
        match self.predictor {
            1 => Ok(()),
            2 => {
                // Sample words in file byte order, added with wrap-around (libtiff does the
                // same for floats: the words are differenced as integers).
                let get = |b: &[u8]| -> u64 {
                    let mut v = 0u64;
                    if self.big_endian {
                        for &x in b {
                            v = (v << 8) | u64::from(x);
                        }
                    } else {
                        for &x in b.iter().rev() {
                            v = (v << 8) | u64::from(x);
                        }
                    }
                    v
                };
                let mask = if bps == 8 {
                    u64::MAX
                } else {
                    (1u64 << (8 * bps)) - 1
                };
                for i in spp..n * spp {
                    let prev = get(&row[(i - spp) * bps..(i - spp + 1) * bps]);
                    let cur = get(&row[i * bps..(i + 1) * bps]);
                    let v = cur.wrapping_add(prev) & mask;
                    let dst = &mut row[i * bps..(i + 1) * bps];
                    for (k, d) in dst.iter_mut().enumerate() {
                        let shift = if self.big_endian {
                            8 * (bps - 1 - k)
                        } else {
                            8 * k
                        };
                        *d = (v >> shift) as u8;
                    }
                }
                Ok(())
            }
            3 => {
                // Byte differencing over the row with stride spp, then byte planes (MSB
                // first) back to samples, written in file byte order.
                for i in spp..row.len() {
                    row[i] = row[i].wrapping_add(row[i - spp]);
                }
                let tmp = row.to_vec();
                let wc = n * spp;
                for s in 0..wc {
                    for b in 0..bps {
                        let byte = tmp[b * wc + s];
                        let k = if self.big_endian { b } else { bps - 1 - b };
                        row[s * bps + k] = byte;
                    }
                }
                Ok(())
            }
            p => Err(DemError::Unsupported {
                path: path.into(),
                what: format!("Predictor = {p}"),
                supported: "1 (none), 2 (horizontal), 3 (floating point)".into(),
            }),
        }
    }

    fn sample(&self, b: &[u8]) -> f32 {
        let mut a = [0u8; 8];
        let n = b.len();
        if self.big_endian {
            a[8 - n..].copy_from_slice(b);
            a[..8 - n].fill(0);
        } else {
            a[..n].copy_from_slice(b);
        }
        let u = if self.big_endian {
            u64::from_be_bytes(a)
        } else {
            u64::from_le_bytes(a)
        };
        let bits = 8 * n as u32;
        match (self.sample_format, n) {
            (3, 4) => f32::from_bits(u as u32),
            (3, 8) => f64::from_bits(u) as f32,
            (2, _) => {
                // Sign-extend.
                let shift = 64 - bits;
                (((u << shift) as i64) >> shift) as f32
            }
            _ => u as f32,
        }
    }
}

/// PackBits (TIFF 6.0 §9) to at most `want` bytes.
fn packbits(src: &[u8], want: usize) -> Option<Vec<u8>> {
    let mut out = Vec::with_capacity(want);
    let mut i = 0;
    while i < src.len() && out.len() < want {
        let n = src[i] as i8;
        i += 1;
        if n >= 0 {
            let k = n as usize + 1;
            out.extend_from_slice(src.get(i..i + k)?);
            i += k;
        } else if n != -128 {
            let k = (1 - n as isize) as usize;
            out.extend(std::iter::repeat_n(*src.get(i)?, k));
            i += 1;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packbits_example_from_the_spec() {
        // TIFF 6.0 §9's example.
        let src = [
            0xFE, 0xAA, 0x02, 0x80, 0x00, 0x2A, 0xFD, 0xAA, 0x03, 0x80, 0x00, 0x2A, 0x22, 0xF7,
            0xAA,
        ];
        let want = [
            0xAA, 0xAA, 0xAA, 0x80, 0x00, 0x2A, 0xAA, 0xAA, 0xAA, 0xAA, 0x80, 0x00, 0x2A, 0x22,
            0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA,
        ];
        assert_eq!(packbits(&src, want.len()).unwrap(), want);
        assert!(packbits(&[0x05, 1], 6).is_none());
    }
}
