//! The exact number type's hot operations against the plain big rational:
//! parsing the tokens of `.hexex` files, comparing parameters, and the split
//! interpolation `p + λ (q − p)` with `λ = (v − p) / (q − p)`.

use std::hint::black_box;
use std::time::Duration;

use brushfire::Rational;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use num_rational::BigRational;

/// Token kinds as they occur in the dev data: small integers, fractions
/// written from doubles (dyadic, numerators near 2⁵²), and the wide
/// non-dyadic fractions of a sanitized file.
fn tokens() -> Vec<(&'static str, Vec<&'static str>)> {
    vec![
        ("integers", vec!["0", "-3", "17", "5", "-12", "4"]),
        (
            "dyadic",
            vec![
                "-52231967/2097152",
                "164795691119011/17592186044416",
                "346911421666379/140737488355328",
                "-1732831684606579/70368744177664",
                "19764661/2097152",
                "85015263/33554432",
            ],
        ),
        (
            "wide",
            vec![
                "1642886427271550750116511634347630255863867526486832871881/16299315804728527034251382291973885022194638996558053376",
                "-906927316977253/35184372088832",
                "228942256405385/2199023255552",
                "1363309757743329/35184372088832",
                "-65143339520193/17592186044416",
                "881864246635229/35184372088832",
            ],
        ),
    ]
}

fn big(token: &str) -> BigRational {
    token.parse().expect("a rational token")
}

fn ours(token: &str) -> Rational {
    Rational::parse(token).expect("a rational token")
}

fn split_ours(v: &[Rational]) -> Rational {
    let lambda = &(&v[2] - &v[0]) / &(&v[1] - &v[0]);
    &v[3] + &(&lambda * &(&v[4] - &v[3]))
}

fn split_big(v: &[BigRational]) -> BigRational {
    let lambda = (&v[2] - &v[0]) / (&v[1] - &v[0]);
    &v[3] + &lambda * (&v[4] - &v[3])
}

fn rational(c: &mut Criterion) {
    let mut g = c.benchmark_group("rational");
    g.measurement_time(Duration::from_secs(2))
        .warm_up_time(Duration::from_millis(500));
    for (kind, toks) in tokens() {
        g.bench_function(BenchmarkId::new("parse/ours", kind), |b| {
            b.iter(|| toks.iter().map(|t| ours(black_box(t))).collect::<Vec<_>>())
        });
        g.bench_function(BenchmarkId::new("parse/big", kind), |b| {
            b.iter(|| toks.iter().map(|t| big(black_box(t))).collect::<Vec<_>>())
        });
        let (o, r): (Vec<Rational>, Vec<BigRational>) =
            toks.iter().map(|t| (ours(t), big(t))).unzip();
        g.bench_function(BenchmarkId::new("compare/ours", kind), |b| {
            b.iter(|| {
                o.iter()
                    .zip(o.iter().skip(1))
                    .filter(|(x, y)| black_box(x) < black_box(y))
                    .count()
            })
        });
        g.bench_function(BenchmarkId::new("compare/big", kind), |b| {
            b.iter(|| {
                r.iter()
                    .zip(r.iter().skip(1))
                    .filter(|(x, y)| black_box(x) < black_box(y))
                    .count()
            })
        });
        g.bench_function(BenchmarkId::new("split/ours", kind), |b| {
            b.iter(|| split_ours(black_box(&o)))
        });
        g.bench_function(BenchmarkId::new("split/big", kind), |b| {
            b.iter(|| split_big(black_box(&r)))
        });
    }
    g.finish();
}

criterion_group!(benches, rational);
criterion_main!(benches);
