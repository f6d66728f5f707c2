:- module(test_workers, []).

:- use_module(library(plunit)).
:- use_module(library(time)).
:- use_module(library(apply)).
:- use_module(library(yall)).
:- use_module(library(qgolog/experiments/workers)).

:- begin_tests(workers).

test(bindings_of_every_goal) :-
    numlist(1, 20, Ns),
    maplist([N, Y, Y is N * N]>>true, Ns, Ys, Goals),
    workers_run(2, Goals),
    maplist([N, Y]>>(Y =:= N * N), Ns, Ys).

test(first_solution_only) :-
    workers_run(2, [member(X, [a, b]), member(Y, [c, d])]),
    assertion(X-Y == a-c).

test(one_job_runs_in_the_caller) :-
    thread_self(Me),
    workers_run(1, [thread_self(T)]),
    assertion(T == Me).

test(a_failing_goal_fails, [fail]) :-
    workers_run(2, [true, fail, true]).

test(an_error_is_rethrown, [error(type_error(evaluable, foo/0))]) :-
    workers_run(2, [true, _ is foo + 1, true]).

test(maplist) :-
    workers_maplist([X, Y]>>(Y is X + 1), [1, 2, 3, 4], Ys),
    assertion(Ys == [2, 3, 4, 5]).

test(bad_jobs, [error(type_error(positive_integer, 0))]) :-
    workers_run(0, [true]).

%   A time limit that fires at any moment (while the workers start,
%   while the goals are sent, while they run) leaves no worker behind.
test(no_worker_outlives_a_time_limit,
     [forall(member(Limit, [0.0001, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.02]))]) :-
    threads(Before),
    length(Goals, 200),
    maplist(=(spin), Goals),
    catch(call_with_time_limit(Limit, workers_run(2, test_workers:Goals)),
          time_limit_exceeded, true),
    threads(After),
    assertion(After == Before).

test(no_worker_outlives_an_error) :-
    threads(Before),
    catch(workers_run(2, [spin, throw(stop_here), spin]), stop_here, true),
    threads(After),
    assertion(After == Before).

:- end_tests(workers).

spin :-
    repeat,
    fail.

threads(Ts) :-
    findall(T, thread_property(T, status(_)), Ts0),
    msort(Ts0, Ts).
