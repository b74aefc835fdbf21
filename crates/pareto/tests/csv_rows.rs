//! `csv_matrix::RowReader` (streamed rows, for `firepath evaluate`) reads exactly what
//! `read_matrix_with` reads and refuses exactly what it refuses, with the same messages.

use pareto::csv_matrix::{read_matrix_with, CsvLimits, RowReader, Width};

/// The rows (line, values) or the error message of one reader.
type Read = Result<Vec<(usize, Vec<f64>)>, String>;

fn both(text: &[u8], width: Option<&Width>, limits: &CsvLimits) -> (Read, Read) {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("in.csv");
    std::fs::write(&path, text).unwrap();
    let whole = read_matrix_with(&path, width, limits)
        .map(|m| m.lines.into_iter().zip(m.rows).collect())
        .map_err(|e| e.to_string());
    let streamed = RowReader::open(&path, width, limits)
        .map_err(|e| e.to_string())
        .and_then(|r| r.collect::<Result<Vec<_>, _>>().map_err(|e| e.to_string()));
    (whole, streamed)
}

#[test]
fn streamed_rows_equal_the_whole_file_reader() {
    let limits = CsvLimits::default();
    let two = Width {
        columns: 2,
        why: "two objectives".into(),
    };
    let cases: [&[u8]; 11] = [
        b"1,2\n3,4\n",
        b"\xef\xbb\xbf1,2\r\n\r\n 3 , 4e-3\r\n",
        b"1,2\n\n\n5,6",
        b"",
        b"\n  \n",
        b"1,2\n3\n",
        b"1,x\n",
        b"1,,2\n",
        b"1,inf\n",
        b"1,2\n\xff\xfe\n",
        b"1,2,3\n4,5,6\n",
    ];
    for text in cases {
        let (a, b) = both(text, None, &limits);
        assert_eq!(a, b, "{:?}", String::from_utf8_lossy(text));
        let (a, b) = both(text, Some(&two), &limits);
        assert_eq!(a, b, "{:?} (width 2)", String::from_utf8_lossy(text));
    }
    // The size limit holds for both, as a whole and while reading.
    let small = CsvLimits { max_bytes: 10 };
    let (a, b) = both(b"1,2\n3,4\n5,6\n7,8\n", None, &small);
    assert!(a.as_ref().unwrap_err().contains("csv_bytes"), "{a:?}");
    assert_eq!(a, b);
}
