//! The scan log read back: what was written, rounded as documented.

use alloc::vec;
use alloc::vec::Vec;

use super::*;

fn header() -> Header {
    Header {
        step: 1.0,
        goal: [400.0, 200.0],
        angle_min: -1.0,
        angle_increment: 1.0,
        max_range: 150.0,
        range_unit: 1.0 / 256.0,
        rays: 3,
        scans: 0,
    }
}

#[test]
fn ranges_come_back_rounded_to_the_unit_and_no_return_stays_none() {
    let mut w = LogWriter::new(header());
    let first = Pose::new(120.0, 200.0, 0.0);
    let second = Pose::new(121.0, 200.0, 0.1);
    // 10.5 and 99.75 are multiples of 1/256; 20.001 rounds to 5120/256 = 20;
    // 150 (the sensor's range) and infinity are no return.
    w.push(first, &[10.5, 20.001, 150.0]).unwrap();
    w.push(second, &[f64::INFINITY, 99.75, 10.5]).unwrap();
    let bytes = w.finish().unwrap();
    let mut log = ScanLog::parse(&bytes).unwrap();
    assert_eq!(log.header().scans, 2);
    let a = log.next_cycle().unwrap().unwrap();
    let b = log.next_cycle().unwrap().unwrap();
    assert!(log.next_cycle().is_none());
    assert_eq!((a.seq, a.pose, b.seq, b.pose), (0, first, 1, second));
    assert_eq!(a.scan.ranges, vec![10.5, 20.0, 150.0]);
    assert_eq!(b.scan.ranges, vec![150.0, 99.75, 10.5]);
    // Two returns each: rays at −1 and 0 rad for the first scan.
    assert_eq!(a.scan.points.len(), 2);
    let ahead = a.scan.points[1];
    assert_eq!((ahead.x, ahead.y), (140.0, 200.0));
}

#[test]
fn a_steady_scan_costs_about_a_byte_per_ray() {
    let mut w = LogWriter::new(Header { rays: 100, ..header() });
    let ranges: Vec<f64> = (0..100).map(|i| 50.0 + f64::from(i)).collect();
    for _ in 0..10 {
        w.push(Pose::new(0.0, 0.0, 0.0), &ranges).unwrap();
    }
    let bytes = w.finish().unwrap();
    // Magic 8, header seven f64 and two one-byte varints: 8 + 56 + 2 = 66.
    // Each scan: pose 24 + length 1.
    // The first scan's codes 12 800 ..= 38 144 zigzag to 25 600 ..= 76 288,
    // three varint bytes each; the nine repeats are zero deltas, one byte.
    assert_eq!(bytes.len(), 66 + 10 * 25 + 100 * 3 + 9 * 100);
}

#[test]
fn bytes_without_the_magic_are_refused() {
    assert_eq!(ScanLog::parse(b"BUGSCAN0rest").unwrap_err(), LogError::BadMagic);
}

#[test]
fn a_scan_with_the_wrong_number_of_rays_is_refused() {
    let mut w = LogWriter::new(header());
    let e = w.push(Pose::new(0.0, 0.0, 0.0), &[1.0]).unwrap_err();
    assert_eq!(
        e,
        LogError::RayCount {
            scan: 0,
            rays: 1,
            expected: 3
        }
    );
}

#[test]
fn a_cut_log_is_a_decode_error_naming_the_scan() {
    let mut w = LogWriter::new(header());
    w.push(Pose::new(0.0, 0.0, 0.0), &[1.0, 2.0, 3.0]).unwrap();
    let bytes = w.finish().unwrap();
    let mut log = ScanLog::parse(&bytes[..bytes.len() - 2]).unwrap();
    let e = log.next_cycle().unwrap().unwrap_err();
    assert!(matches!(e, LogError::Decode { part: "scan", .. }), "{e:?}");
}
