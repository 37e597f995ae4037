//! The portable generator behind every simulated noise term.
//!
//! ChaCha8 (rand_chacha), keyed by `SeedableRng::seed_from_u64(seed)` (rand_core expands the u64 to
//! the 32-byte key with a PCG32 stream, a documented, value-stable algorithm), with one ChaCha
//! stream (the 64-bit nonce) per trial and noise term: `stream = trial·64 + term`. Each term draws
//! only from its own stream, in sample order, so a record is the same for any chunk size and any
//! number of threads. Across platforms: ChaCha is integer arithmetic, and the normal deviates come
//! from rand_distr's ziggurat `StandardNormal`, whose tables are constants and whose only calls to
//! the platform's `ln`/`exp` are in its rare tail and wedge steps; a libm that rounds those
//! differently in the last bit would change those few deviates, and the bit-exact pins in
//! `tests/integration/sim_noise.rs` would catch it.

use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::SeedableRng;

/// Streams reserved per trial: the fixed terms below plus up to [`MAX_MARKOV_TERMS`] Markov terms.
const STREAMS_PER_TRIAL: u64 = 64;

/// Most Markov (correlated) noise terms one simulation may carry.
pub const MAX_MARKOV_TERMS: usize = 58;

/// The noise terms that draw random numbers, each from its own stream.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stream {
    /// N, white rate noise.
    AngleRandomWalk,
    /// B, flicker rate noise.
    BiasInstability,
    /// K, rate random walk.
    RateRandomWalk,
    /// Q, white angle noise, when N is not given (with N, the two are one moving average drawn
    /// from the N stream; see `noise.rs`).
    Quantization,
    /// The draws of a test's setup rather than of the gyro's noise: a mounting error within its
    /// tolerance, a set point within its tolerance (a 12.9.3.2.1 chamber temperature, a 12.11.3.3.1
    /// stabilization temperature), a turn-on bias (12.11.3).
    Setup,
    /// The i-th Markov term.
    Markov(usize),
}

impl Stream {
    fn index(self) -> u64 {
        match self {
            Stream::AngleRandomWalk => 0,
            Stream::BiasInstability => 1,
            Stream::RateRandomWalk => 2,
            Stream::Quantization => 3,
            Stream::Setup => 4,
            Stream::Markov(i) => 6 + i as u64,
        }
    }
}

/// The generator of one term in one trial.
pub fn generator(seed: u64, trial: u64, stream: Stream) -> ChaCha8Rng {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    rng.set_stream(
        trial
            .wrapping_mul(STREAMS_PER_TRIAL)
            .wrapping_add(stream.index()),
    );
    rng
}
