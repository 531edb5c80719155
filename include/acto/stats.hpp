#pragma once
// acto stats module: kernel density estimate and potential of mean force, Pearson correlation
// matrix, Welch power spectral density (with its FFT), empirical CDF.
#include "acto/stats/correlation.hpp"
#include "acto/stats/ecdf.hpp"
#include "acto/stats/fft.hpp"
#include "acto/stats/kde.hpp"
#include "acto/stats/pmf.hpp"
#include "acto/stats/spectrum.hpp"
