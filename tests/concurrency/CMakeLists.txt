# Calls from several threads (concurrency_test.cpp): ordinary tests in every
# build; the tsan preset builds and runs only these, under ThreadSanitizer.
ltlmp_add_test(test_concurrency LABELS concurrency SOURCES concurrency_test.cpp
               LIBS ltlmp::motion ltlmp::scene ltlmp::automaton)
