//! A compressed GeoTIFF strip that inflates without bound (issue #6, resource limits): a 16 × 16
//! float raster whose one deflate strip would expand to 1 GiB of zeros from 6.5 MB of input.
//! The reader must decode no more than the declared raster, so the process's peak memory stays
//! far below the bomb's size whatever the decoder does with the rest of the stream.

use std::path::Path;

use terrain::geotiff::read_geotiff;
use terrain::ReadLimits;

/// Bits written least-significant first, as deflate (RFC 1951 §3.1.1) packs them.
#[derive(Default)]
struct BitWriter {
    bytes: Vec<u8>,
    bit: u32,
}

impl BitWriter {
    fn push_bit(&mut self, b: u32) {
        if self.bit == 0 {
            self.bytes.push(0);
        }
        if b != 0 {
            *self.bytes.last_mut().unwrap() |= 1 << self.bit;
        }
        self.bit = (self.bit + 1) % 8;
    }
    /// A Huffman code: most significant bit first (§3.1.1).
    fn push_code(&mut self, code: u32, len: u32) {
        for i in (0..len).rev() {
            self.push_bit((code >> i) & 1);
        }
    }
}

/// A zlib stream (RFC 1950) of one fixed-Huffman deflate block: a literal 0, then `repeats`
/// copies of (length 258, distance 1) — `1 + 258·repeats` zero bytes. No end-of-block and no
/// checksum: a decoder that reads to the end must fail, one that stops at the raster's size
/// never gets there.
fn zero_bomb(repeats: usize) -> Vec<u8> {
    let mut w = BitWriter::default();
    w.push_bit(1); // BFINAL
    w.push_bit(1); // BTYPE = 01 (fixed Huffman), low bit first
    w.push_bit(0);
    w.push_code(0x30, 8); // literal 0
    for _ in 0..repeats {
        w.push_code(0xC5, 8); // length symbol 285 = 258, no extra bits
        w.push_code(0, 5); // distance code 0 = 1, no extra bits
    }
    let mut out = vec![0x78, 0x01];
    out.extend(w.bytes);
    out
}

/// A little-endian TIFF: 16 × 16 f32, one deflate strip holding `strip`.
fn tiff_with_strip(strip: &[u8]) -> Vec<u8> {
    let (w, h) = (16u32, 16u32);
    // (tag, type, count, value): type 3 = SHORT, 4 = LONG.
    let entries: [(u16, u16, u32, u32); 10] = [
        (256, 4, 1, w),                  // ImageWidth
        (257, 4, 1, h),                  // ImageLength
        (258, 3, 1, 32),                 // BitsPerSample
        (259, 3, 1, 8),                  // Compression = Adobe deflate
        (262, 3, 1, 1),                  // PhotometricInterpretation = BlackIsZero
        (273, 4, 1, 0),                  // StripOffsets (patched below)
        (277, 3, 1, 1),                  // SamplesPerPixel
        (278, 4, 1, h),                  // RowsPerStrip
        (279, 4, 1, strip.len() as u32), // StripByteCounts
        (339, 3, 1, 3),                  // SampleFormat = IEEE float
    ];
    let ifd_len = 2 + entries.len() * 12 + 4;
    let data_offset = (8 + ifd_len) as u32;
    let mut out = Vec::new();
    out.extend(b"II");
    out.extend(42u16.to_le_bytes());
    out.extend(8u32.to_le_bytes());
    out.extend((entries.len() as u16).to_le_bytes());
    for (tag, typ, count, value) in entries {
        let value = if tag == 273 { data_offset } else { value };
        out.extend(tag.to_le_bytes());
        out.extend(typ.to_le_bytes());
        out.extend(count.to_le_bytes());
        if typ == 3 {
            out.extend((value as u16).to_le_bytes());
            out.extend([0, 0]);
        } else {
            out.extend(value.to_le_bytes());
        }
    }
    out.extend(0u32.to_le_bytes());
    assert_eq!(out.len() as u32, data_offset);
    out.extend(strip);
    out
}

/// The process's peak resident memory so far, in KiB (Linux `VmHWM`).
fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

#[test]
fn a_deflate_bomb_strip_decodes_only_the_declared_raster() {
    const GIB: usize = 1 << 30;
    let bomb = zero_bomb(GIB / 258);
    assert!(bomb.len() < 8 << 20, "{} bytes", bomb.len());
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("bomb.tif");
    std::fs::write(&path, tiff_with_strip(&bomb)).unwrap();
    drop(bomb);

    let before = peak_rss_kib();
    let result = read_geotiff(Path::new(&path), &ReadLimits::default());
    let after = peak_rss_kib();
    match result {
        // The decoder stopped after the 1024 bytes it needed: all heights are the zeros.
        Ok(dem) => {
            assert_eq!((dem.rows(), dem.cols()), (16, 16));
            assert!(dem.heights().iter().all(|&z| z == 0.0));
        }
        // Or it refused the stream; the message must name the file.
        Err(e) => assert!(e.to_string().contains("bomb.tif"), "{e}"),
    }
    if let (Some(b), Some(a)) = (before, after) {
        // The compressed strip itself (6.5 MB) may be buffered; the 1 GiB must not be.
        let grown_mib = a.saturating_sub(b) / 1024;
        assert!(grown_mib < 128, "peak memory grew by {grown_mib} MiB");
    }
}

#[test]
fn the_bomb_builder_makes_a_real_deflate_stream() {
    // A small bomb, fully valid apart from its missing end: inflating it by hand with a
    // reference decoder would need a dependency, so check what the TIFF reader sees instead:
    // a 16 × 16 raster needs 1024 bytes; 3 repeats give 775, too few, so the read must fail.
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("short.tif");
    std::fs::write(&path, tiff_with_strip(&zero_bomb(3))).unwrap();
    let e = read_geotiff(&path, &ReadLimits::default()).unwrap_err();
    assert!(e.to_string().contains("short.tif"), "{e}");
}
