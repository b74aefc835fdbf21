#!/usr/bin/env bash
# Regenerates the GDAL cross-check corpus of crates/terrain/tests/gdal_corpus.rs: small (40 x 30
# cell) GeoTIFF DEMs in CRSs from several continents and hemispheres, written with GDAL, and
# reference.json with what GDAL / PROJ say about them (size, geotransform, CRS, min/max, NoData
# count, sampled heights, latitude/longitude of pixel positions in the CRS's own datum).
#
# Needs Debian's gdal-bin and python3-gdal (GDAL 3.6 / PROJ 9.1 were used):
#   apt-get install gdal-bin python3-gdal
# Run from anywhere: crates/terrain/tests/data/gdal/make.sh
set -euo pipefail
cd "$(dirname "$0")"
rm -f ./*.tif ./*.asc ./*.prj ./*.aux.xml reference.json
/usr/bin/python3 - <<'PY'
import json, math
import numpy as np
from osgeo import gdal, osr
gdal.UseExceptions()
osr.UseExceptions()

ROWS, COLS = 30, 40

def heights(rows=ROWS, cols=COLS):
    r, c = np.mgrid[0:rows, 0:cols].astype(np.float64)
    return (150.0 + 2.5 * c - 1.5 * r + 20.0 * np.sin(c / 6.0) * np.cos(r / 5.0)).astype(np.float32)

def srs_of(epsg):
    s = osr.SpatialReference()
    s.ImportFromEPSG(epsg)
    s.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    return s

def wgs84():
    s = srs_of(4326)
    return s

# name: (EPSG, centre lat, centre lon, pixel size in CRS units, compression options)
VARIANTS = {
    "utm33n_austria": (32633, 47.3, 13.4, 30.0, []),
    "utm18s_peru": (32718, -13.5, -72.0, 25.0, ["COMPRESS=LZW"]),
    "bng_scotland": (27700, 56.8, -5.0, 10.0, ["COMPRESS=DEFLATE"]),
    "nztm_alps": (2193, -43.6, 170.2, 8.0, []),
    "lambert93_massif": (2154, 45.2, 3.0, 25.0, ["COMPRESS=DEFLATE"]),
    "statcan_lcc_rockies": (3347, 51.2, -116.0, 20.0, []),
    "antarctic_ps": (3031, -77.5, 166.5, 100.0, []),
    "arctic_ps_greenland": (3413, 72.0, -40.0, 50.0, ["COMPRESS=LZW"]),
    "webmerc_victoria": (3857, -37.5, 145.5, 10.0, []),
    "webmerc_christmas": (3857, -10.49, 105.63, 5.0, []),
    "geographic_alps": (4326, 46.0, 7.5, 1.0 / 3600.0, []),
}

ref = {"generator": "GDAL " + gdal.__version__ + ", PROJ " + ".".join(map(str, (osr.GetPROJVersionMajor(), osr.GetPROJVersionMinor(), osr.GetPROJVersionMicro()))), "files": {}}

def create(name, epsg, lat, lon, px, opts, data, nodata=None):
    srs = srs_of(epsg)
    to_map = osr.CoordinateTransformation(wgs84(), srs)
    cx, cy, _ = to_map.TransformPoint(lon, lat)
    rows, cols = data.shape
    # Round the origin to whole pixels, as real products are.
    tlx = round((cx - 0.5 * cols * px) / px) * px
    tly = round((cy + 0.5 * rows * px) / px) * px
    path = name + ".tif"
    ds = gdal.GetDriverByName("GTiff").Create(path, cols, rows, 1, gdal.GDT_Float32, opts)
    ds.SetGeoTransform((tlx, px, 0.0, tly, 0.0, -px))
    ds.SetProjection(srs.ExportToWkt())
    b = ds.GetRasterBand(1)
    if nodata is not None:
        b.SetNoDataValue(nodata)
    b.WriteArray(data)
    ds = None
    return path

def describe(path, name, epsg):
    ds = gdal.Open(path)
    b = ds.GetRasterBand(1)
    a = b.ReadAsArray().astype(np.float64)
    nd = b.GetNoDataValue()
    mask = np.isfinite(a)
    if nd is not None:
        mask &= a != np.float32(nd)
    gt = ds.GetGeoTransform()
    srs = ds.GetSpatialRef()
    srs.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    geog = srs.CloneGeogCS()
    geog.SetAxisMappingStrategy(osr.OAMS_TRADITIONAL_GIS_ORDER)
    to_geo = osr.CoordinateTransformation(srs, geog)
    points = []
    # Fractional raster positions (column, row from the top-left corner, in pixels).
    for (c, r) in [(0.0, 0.0), (0.5, 0.5), (20.0, 15.0), (39.5, 29.5), (40.0, 30.0), (7.25, 22.75), (33.0, 4.5)]:
        x = gt[0] + c * gt[1] + r * gt[2]
        y = gt[3] + c * gt[4] + r * gt[5]
        lon, lat, _ = to_geo.TransformPoint(x, y)
        points.append({"col": c, "row": r, "map_x": x, "map_y": y, "lat_deg": lat, "lon_deg": lon})
    samples = []
    for (r, c) in [(0, 0), (15, 20), (29, 39), (3, 31), (22, 7)]:
        v = float(a[r, c])
        samples.append({"row": r, "col": c, "value": v if mask[r, c] else None})
    ref["files"][path] = {
        "epsg": int(srs.GetAuthorityCode(None)) if srs.GetAuthorityCode(None) else None,
        "geographic_datum": geog.GetAttrValue("DATUM"),
        "cols": ds.RasterXSize,
        "rows": ds.RasterYSize,
        "bands": ds.RasterCount,
        "geotransform": list(gt),
        "nodata_value": nd,
        "min": float(a[mask].min()),
        "max": float(a[mask].max()),
        "nodata_count": int((~mask).sum()),
        "samples": samples,
        "points": points,
    }

for name, (epsg, lat, lon, px, opts) in VARIANTS.items():
    path = create(name, epsg, lat, lon, px, opts, heights())
    describe(path, name, epsg)

# An interior void (a "lake" of NoData cells, 6 x 5) in a UTM DEM, and a gdalwarp output with
# NoData edges (UTM 33N reprojected to the European LAEA grid, EPSG:3035).
lake = heights()
lake[10:15, 12:18] = -9999.0
describe(create("utm33n_lake", 32633, 47.3, 13.4, 30.0, [], lake, nodata=-9999.0), "utm33n_lake", 32633)
gdal.Warp("laea_warped_edges.tif", "utm33n_austria.tif", dstSRS="EPSG:3035", xRes=30.0, yRes=30.0,
          dstNodata=-9999.0, resampleAlg="bilinear", outputType=gdal.GDT_Float32)
describe("laea_warped_edges.tif", "laea_warped_edges", 3035)

# Esri ASCII grids with the Esri-dialect .prj GDAL writes beside them (no EPSG code in it).
for name in ["utm33n_austria", "bng_scotland", "webmerc_victoria", "geographic_alps",
             "lambert93_massif", "antarctic_ps", "statcan_lcc_rockies"]:
    gdal.Translate(name + ".asc", name + ".tif", format="AAIGrid", creationOptions=["DECIMAL_PRECISION=3"])
    describe(name + ".asc", name, None)

# Encodings of one DEM: read ones are checked like the rest; refused ones must be refused in
# one line naming the feature (and suggesting the gdal_translate command that converts them).
src = "utm33n_austria.tif"
for name, kw in {
    "fmt_deflate_pred2_int16": dict(outputType=gdal.GDT_Int16, creationOptions=["COMPRESS=DEFLATE", "PREDICTOR=2"]),
    "fmt_deflate_pred3_float32": dict(creationOptions=["COMPRESS=DEFLATE", "PREDICTOR=3"]),
    "fmt_deflate_pred3_float64": dict(outputType=gdal.GDT_Float64, creationOptions=["COMPRESS=DEFLATE", "PREDICTOR=3", "TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"]),
    "fmt_lzw_bigendian_uint16": dict(outputType=gdal.GDT_UInt16, creationOptions=["COMPRESS=LZW", "ENDIANNESS=BIG"]),
    "fmt_zstd_float32": dict(creationOptions=["COMPRESS=ZSTD"]),
    "fmt_zstd_pred3_float64_tiled": dict(outputType=gdal.GDT_Float64, creationOptions=["COMPRESS=ZSTD", "PREDICTOR=3", "TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"]),
    "fmt_zstd_pred2_int16_bigendian": dict(outputType=gdal.GDT_Int16, creationOptions=["COMPRESS=ZSTD", "PREDICTOR=2", "ENDIANNESS=BIG"]),
    "fmt_deflate_pred2_float32": dict(creationOptions=["COMPRESS=DEFLATE", "PREDICTOR=2"]),
    "fmt_packbits_pred2_float64_bigendian": dict(outputType=gdal.GDT_Float64, creationOptions=["COMPRESS=PACKBITS", "PREDICTOR=2", "ENDIANNESS=BIG"]),
}.items():
    gdal.Translate(name + ".tif", src, **kw)
    describe(name + ".tif", name, 32633)
# Two bands (band 2 = band 1 + 1000), interleaved by pixel and by band; band 1 is read by
# default, band 2 on request.
base = gdal.Open(src)
a1 = base.GetRasterBand(1).ReadAsArray()
for name, opts in [("fmt_two_bands_pixel", ["INTERLEAVE=PIXEL", "COMPRESS=DEFLATE"]),
                   ("fmt_two_bands_band_zstd", ["INTERLEAVE=BAND", "COMPRESS=ZSTD", "TILED=YES", "BLOCKXSIZE=16", "BLOCKYSIZE=16"])]:
    ds = gdal.GetDriverByName("GTiff").Create(name + ".tif", COLS, ROWS, 2, gdal.GDT_Float32, opts)
    ds.SetGeoTransform(base.GetGeoTransform())
    ds.SetProjection(base.GetProjection())
    ds.GetRasterBand(1).WriteArray(a1)
    ds.GetRasterBand(2).WriteArray(a1 + 1000.0)
    ds = None
    describe(name + ".tif", name, 32633)
    ds2 = gdal.Open(name + ".tif")
    b2 = ds2.GetRasterBand(2).ReadAsArray()
    ds2 = None
    ref["files"][name + ".tif"]["band2_samples"] = [{"row": r, "col": c, "value": float(b2[r, c])} for (r, c) in [(0, 0), (15, 20), (29, 39)]]
base = None
ref["refused"] = {}
for name, feature, kw in [
    ("fmt_lzma", "LZMA compression", dict(creationOptions=["COMPRESS=LZMA"])),
    ("fmt_lerc", "LERC compression", dict(creationOptions=["COMPRESS=LERC"])),
]:
    gdal.Translate(name + ".tif", src, **kw)
    ref["refused"][name + ".tif"] = feature

# A VRT (read only with the `gdal` cargo feature) over the UTM file.
gdal.Translate("utm33n_austria.vrt", src, format="VRT")

# Reference lat/lon (GDA94, PROJ) of positions on the shared SPSO DEM, when it is beside the
# workspace; only PROJ's numbers are written, not the file.
import os
christmas = "../../../../../../shared/data/ChrismasTerrain.tif"
if os.path.exists(christmas):
    describe(christmas, "christmas", 28348)
    entry = ref["files"].pop(christmas)
    ref["christmas"] = {"geographic_datum": entry["geographic_datum"], "points": entry["points"]}

with open("reference.json", "w") as f:
    json.dump(ref, f, indent=1, sort_keys=True)
    f.write("\n")
PY
rm -f ./*.aux.xml ./*.asc.aux.xml
ls -l
