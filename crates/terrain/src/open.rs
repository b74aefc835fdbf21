//! [`Dem::open`]: picks the reader from the file's magic bytes, then its extension.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use crate::dem::Dem;
use crate::error::DemError;
use crate::limits::ReadLimits;
use crate::{ascii_grid, geotiff, hgt};

impl Dem {
    /// Opens a GeoTIFF (`II*\0`/`MM\0*` magic), an SRTM `.hgt` or an Esri ASCII grid
    /// (`.asc`, or text starting with `ncols`/`nrows`), with the default [`ReadLimits`].
    pub fn open(path: impl AsRef<Path>) -> Result<Dem, DemError> {
        Self::open_with_limits(path, &ReadLimits::default())
    }

    /// Band `band` (1-based) of a multi-band GeoTIFF, with explicit limits. Other formats have
    /// one band; asking for another is an error naming the file.
    pub fn open_band(
        path: impl AsRef<Path>,
        limits: &ReadLimits,
        band: usize,
    ) -> Result<Dem, DemError> {
        let path = path.as_ref();
        let native = Self::open_band_native(path, limits, band);
        #[cfg(feature = "gdal")]
        if let Err(DemError::Unsupported { .. }) = &native {
            if path.is_file() {
                return crate::gdal_reader::read_with_gdal(path, limits, band);
            }
        }
        native
    }

    fn open_band_native(path: &Path, limits: &ReadLimits, band: usize) -> Result<Dem, DemError> {
        if band == 1 {
            return Self::open_native(path, limits);
        }
        let dem = Self::open_native(path, limits)?;
        if dem.band_count() == 1 {
            return Err(DemError::invalid(
                format!("band of {}", path.display()),
                band,
                "1 (the file has 1 band)",
            ));
        }
        geotiff::read_geotiff_band(path, limits, band)
    }

    /// [`Dem::open`] with explicit resource limits. With the `gdal` feature, a file the
    /// pure-Rust readers refuse as unsupported (or do not recognise) is opened through GDAL.
    pub fn open_with_limits(path: impl AsRef<Path>, limits: &ReadLimits) -> Result<Dem, DemError> {
        let path = path.as_ref();
        let native = Self::open_native(path, limits);
        #[cfg(feature = "gdal")]
        if let Err(DemError::Unsupported { .. }) = &native {
            if path.is_file() {
                return crate::gdal_reader::read_with_gdal(path, limits, 1);
            }
        }
        native
    }

    fn open_native(path: &Path, limits: &ReadLimits) -> Result<Dem, DemError> {
        let mut head = [0u8; 8];
        let n = {
            let mut f = open_regular_file(path)?;
            let mut n = 0;
            while n < head.len() {
                match f.read(&mut head[n..]) {
                    Ok(0) => break,
                    Ok(k) => n += k,
                    Err(source) => {
                        return Err(DemError::Io {
                            path: path.into(),
                            source,
                        })
                    }
                }
            }
            n
        };
        let head = &head[..n];
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        if head.starts_with(b"II*\0")
            || head.starts_with(b"MM\0*")
            || head.starts_with(b"II+\0")
            || head.starts_with(b"MM\0+")
        {
            return geotiff::read_geotiff(path, limits);
        }
        match ext.as_deref() {
            Some("hgt") => return hgt::read_hgt(path, limits),
            Some("tif" | "tiff") => {
                return Err(DemError::format(
                    path,
                    format!("first bytes {head:02x?}"),
                    "a TIFF signature (II*\\0 or MM\\0*)",
                ))
            }
            _ => {}
        }
        let text_start = String::from_utf8_lossy(head).to_ascii_lowercase();
        if matches!(ext.as_deref(), Some("asc"))
            || text_start.trim_start().starts_with("ncols")
            || text_start.trim_start().starts_with("nrows")
        {
            return ascii_grid::read_ascii_grid(path, limits);
        }
        Err(DemError::Unsupported {
            path: path.into(),
            what: format!("file type (extension {ext:?}, first bytes {head:02x?})"),
            supported: "GeoTIFF (.tif), Esri ASCII grid (.asc), SRTM (.hgt)".into(),
        })
    }
}

/// Opens `path` for reading if it is a regular file (symlinks followed). Devices, FIFOs and
/// folders are refused before `open`: `/dev/zero` would be read without end, and opening a
/// FIFO blocks until a writer appears.
pub(crate) fn open_regular_file(path: &Path) -> Result<File, DemError> {
    let io = |source| DemError::Io {
        path: path.into(),
        source,
    };
    let not_regular = |kind: &str| DemError::Unsupported {
        path: path.into(),
        what: format!("file kind ({kind})"),
        supported: "regular files".into(),
    };
    let kind = outfile::file_kind;
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(kind(&meta)));
    }
    let file = File::open(path).map_err(io)?;
    // The path may have been replaced between the two calls; judge what was opened.
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(not_regular(kind(&meta)));
    }
    Ok(file)
}
