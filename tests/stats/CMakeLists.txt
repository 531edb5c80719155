# stats/ module: kernel density estimate and PMF, correlation, Welch spectrum, FFT, ECDF.
# Reference values come from SciPy/NumPy (fixtures/make_stats_fixtures.py).
acto_test(acto_stats_tests LABEL unit SOURCES
  test_kde.cpp test_pmf.cpp test_correlation.cpp test_spectrum.cpp test_fft.cpp test_ecdf.cpp)
