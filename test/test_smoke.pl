:- module(test_smoke, []).
:- use_module(library(plunit)).

:- begin_tests(smoke).
test(arith) :- X is 1 + 1, X =:= 2.
:- end_tests(smoke).
