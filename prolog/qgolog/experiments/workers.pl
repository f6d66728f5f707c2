:- module(qgolog_experiment_workers,
          [ workers_run/2,              % +Jobs, :Goals
            workers_maplist/3           % :Goal, ?List1, ?List2
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Goals on worker threads that never outlive their caller

The experiments spread their work over `Jobs` threads.  library(thread)'s
concurrent/3 stops its workers only when an exception reaches it while it
waits for an answer; one that arrives a moment earlier or later (a
`--time-limit` firing while the workers are being started or their goals
sent) leaves the workers computing, for minutes, after the command has
ended.  workers_run/2 starts the workers and stops them in one
setup_call_cleanup/3: whatever ends the call (success, failure, an error
in a goal, a signal from outside) every worker is stopped and joined
before workers_run/2 returns.

    ?- workers_run(2, [X = 1, Y is 2 + 3]).
    X = 1, Y = 5.
*/

:- use_module(library(apply)).
:- use_module(library(error)).
:- use_module(library(lists)).

:- meta_predicate
    workers_run(+, :),
    workers_maplist(2, ?, ?).

%!  workers_run(+Jobs:positive_integer, :Goals:list(callable)) is semidet.
%
%   Run each of Goals once, on at most Jobs threads, and unify each
%   goal's variables with the bindings of its first solution, as
%   concurrent/3 does.  Fails when a goal fails; throws the error of a
%   goal that raises one.  The workers are stopped and joined before
%   it returns, whatever ends it.

workers_run(Jobs, M:Goals) :-
    must_be(positive_integer, Jobs),
    must_be(list(callable), Goals),
    length(Goals, N),
    (   ( Jobs =:= 1 ; N =< 1 )
    ->  forall_once(Goals, M)
    ;   W is min(Jobs, N),
        setup_call_cleanup(
            workers_start(W, Queue, Done, Workers),
            workers_answers(Goals, M, W, Queue, Done, Result),
            workers_stop(Workers, [Queue, Done])),
        result_outcome(Result)
    ).

forall_once([], _).
forall_once([G|Gs], M) :-
    once(M:G),
    forall_once(Gs, M).

%!  workers_maplist(:Goal, ?List1, ?List2) is semidet.
%
%   maplist/3 with the calls spread over as many threads as there are
%   cores (flag `cpu_count`).

workers_maplist(Goal, List1, List2) :-
    maplist(maplist_goal(Goal), List1, List2, Goals),
    current_prolog_flag(cpu_count, Cores),
    Jobs is max(1, Cores),
    workers_run(Jobs, qgolog_experiment_workers:Goals).

maplist_goal(Goal, X, Y, call(Goal, X, Y)).

%   Setup (run with signals blocked): the two queues and the threads.
workers_start(W, Queue, Done, Workers) :-
    message_queue_create(Queue),
    message_queue_create(Done),
    length(Workers, W),
    maplist(worker_create(Queue, Done), Workers).

worker_create(Queue, Done, Id) :-
    thread_create(worker_loop(Queue, Done), Id, []).

worker_loop(Queue, Done) :-
    thread_get_message(Queue, Message),
    (   Message = goal(I, Goal, Vars)
    ->  (   catch(Goal, E, true)
        ->  (   var(E)
            ->  thread_send_message(Done, true(I, Vars))
            ;   thread_send_message(Done, error(I, E))
            )
        ;   thread_send_message(Done, false(I))
        ),
        worker_loop(Queue, Done)
    ;   true                            % `stop`: no more goals
    ).

%   Send every goal, then one `stop` per worker, then collect N answers.
workers_answers(Goals, M, W, Queue, Done, Result) :-
    length(Goals, N),
    numlist(1, N, Is),
    maplist(goal_variables, Goals, VarsList),
    maplist(send_goal(Queue, M), Is, Goals, VarsList),
    forall(between(1, W, _), thread_send_message(Queue, stop)),
    Slots =.. [vars|VarsList],
    collect(N, Done, Slots, Result).

goal_variables(Goal, Vars) :-
    term_variables(Goal, Vars).

send_goal(Queue, M, I, Goal, Vars) :-
    thread_send_message(Queue, goal(I, M:Goal, Vars)).

collect(0, _, _, true) :-
    !.
collect(N, Done, Slots, Result) :-
    thread_get_message(Done, Answer),
    (   Answer = true(I, Vars)
    ->  arg(I, Slots, Vars),
        N1 is N - 1,
        collect(N1, Done, Slots, Result)
    ;   Result = Answer                 % false(I) or error(I, E)
    ).

result_outcome(true).                   % false(_): no clause, fails
result_outcome(error(_, E)) :-
    throw(E).

%   Cleanup (run with signals blocked): stop the workers still running,
%   wait for every one, free the queues.
workers_stop(Workers, Queues) :-
    maplist(worker_stop, Workers),
    maplist(worker_join, Workers),
    maplist(message_queue_destroy, Queues).

worker_stop(Id) :-
    (   thread_property(Id, status(running))
    ->  catch(thread_signal(Id, abort), _, true)
    ;   true
    ).

worker_join(Id) :-
    catch(thread_join(Id, _), _, true).
