:- module(qgolog_golog_lookahead,
          [ dfs_search/6,               % +Cx, +E, +S, -P1, -S1, -Step
            first_execution/5,          % +Cx, +E, +S, -Steps, -S1
            conditional_plan/4          % +Cx, +E, +S, -Plan
          ]).

/** <module> IndiGolog's lookahead: search/1, atomic/1 and searchc/1

The depth-first searches of IndiGolog's interpreters/transfinal-search.pl
over the transitions of qgolog_golog_trans (t/7 and f/4, its clauses by
program construct): the first execution in program order, with a cycle
check on the current path, `commit` as a cut, and the conditional plans
of searchc/1 (branch(F) points, sim/1 actions, ??/1 tests kept).
*/

:- use_module(library(lists)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/trans)).

t(P, Cx, S, P1, S1, Step, U) :-
    qgolog_golog_trans:t(P, Cx, S, P1, S1, Step, U).

f(P, Cx, S, U) :-
    qgolog_golog_trans:f(P, Cx, S, U).

                 /*******************************
                 *     SEARCH (IndiGolog's)     *
                 *******************************/

%!  dfs_search(+Cx, +E, +S, -P1, -S1, -Step) is semidet.
%
%   IndiGolog's search/1: a
%   first transition of E, then a depth-first path to a final
%   configuration (transitions in program order, a configuration already
%   on the current path is not entered again).  The program continues
%   as followpath/2 along the path found; `commit` cuts the search.
dfs_search(Cx, E, S, followpath(search, E1, Path), S1, Step) :-
    Counter = count(0),
    program_situation_key(E, S, K0),
    catch(once(( t(E, Cx, S, E1, S1, Step, 0),
                 program_situation_key(E1, S1, K1),
                 K1 \== K0,
                 findpath(Cx, E1, S1, [K1, K0], Counter, Path)
               )),
          qgolog_abort_search, fail).

findpath(Cx, E, S, _, Counter, [c(S, final, E, S)]) :-
    count_node(Cx, Counter, search),
    f(E, Cx, S, 0).
findpath(Cx, E, S, Seen, Counter, [c(S, Step, E1, S1)|Path]) :-
    t(E, Cx, S, E1, S1, Step, 0),
    program_situation_key(E1, S1, K),
    \+ memberchk(K, Seen),
    (   Step == mark(commit)
    ->  (   findpath(Cx, E1, S1, [K|Seen], Counter, Path)
        ->  true
        ;   throw(qgolog_abort_search)
        )
    ;   findpath(Cx, E1, S1, [K|Seen], Counter, Path)
    ).

%!  first_execution(+Cx, +E, +S, -Steps, -S1) is semidet.
%
%   Steps are the steps of the first complete execution of E found
%   depth first (as search/1), S1 the situation it ends in.
first_execution(Cx, E, S, Steps, S1) :-
    Counter = count(0),
    program_situation_key(E, S, K),
    once(findpath(Cx, E, S, [K], Counter, Path)),
    path_steps(Path, Steps, S1).

path_steps([c(S, final, _, _)], [], S).
path_steps([c(_, Step, _, _)|Path], [Step|Steps], S1) :-
    Path \== [],
    path_steps(Path, Steps, S1).

                 /*******************************
                 *    SEARCHC (IndiGolog's)     *
                 *******************************/

%!  conditional_plan(+Cx, +E, +S, -Plan) is semidet.
%
%   IndiGolog's calcCPP/3: a plan
%   (a user program of actions, tests and if(F, P1, P2) on relational
%   fluents F) that executes E whatever branch(F) points find.
conditional_plan(Cx, E, S, Plan) :-
    Counter = count(0),
    catch(once(cpp(E, Cx, S, Counter, Plan)), qgolog_abort_search, fail).

cpp(E, Cx, S, Counter, Plan) :-
    count_node(Cx, Counter, searchc),
    cpp_(E, Cx, S, Counter, Plan).

cpp_(E, Cx, S, _, []) :-
    f(E, Cx, S, 0).
cpp_(seq(E1, E2), Cx, S, Counter, C) :- !,
    cpp(E1, Cx, S, Counter, C1),
    extend_plan(C1, E2, Cx, S, Counter, C).
cpp_(branch(F), _, _, _, [if(F, [], [])]) :- !.
cpp_(E, Cx, S, Counter, C) :-
    t(E, Cx, S, E1, S1, Step, 0),
    cpp_step(Step, E1, Cx, S, S1, Counter, C).

cpp_step(mark(branch(F)), E1, Cx, S, _, Counter, C) :- !,
    cpp(seq(branch(F), E1), Cx, S, Counter, C).
cpp_step(tau, E1, Cx, _, S1, Counter, C) :- !,
    cpp(E1, Cx, S1, Counter, C).
cpp_step(mark(test(P)), E1, Cx, S, _, Counter, [?(P)|C]) :- !,
    cpp(E1, Cx, S, Counter, C).
cpp_step(mark(sim(A)), E1, Cx, _, S1, Counter, [sim(A)|C]) :- !,
    cpp(E1, Cx, S1, Counter, C).
cpp_step(mark(commit), E1, Cx, _, S1, Counter, C) :- !,
    (   cpp(E1, Cx, S1, Counter, C)
    ->  true
    ;   throw(qgolog_abort_search)
    ).
cpp_step(mark(_), E1, Cx, _, S1, Counter, C) :- !,
    cpp(E1, Cx, S1, Counter, C).
cpp_step(act(A), E1, Cx, _, S1, Counter, [A|C]) :-
    cpp(E1, Cx, S1, Counter, C).

extend_plan([sim(A)|C], E, Cx, S, Counter, [sim(A)|C2]) :- !,
    context_domain(Cx, D),
    S = sit(State0, I),
    state_after(D, A, State0, State),
    extend_plan(C, E, Cx, sit(State, I), Counter, C2).
extend_plan([if(F, C1, C2)], E, Cx, S, Counter, [if(F, C3, C4)]) :- !,
    S = sit(State0, I),
    state_update(State0, [F-true], ST),
    state_update(State0, [F-false], SF),
    extend_plan(C1, E, Cx, sit(ST, I), Counter, C3),
    extend_plan(C2, E, Cx, sit(SF, I), Counter, C4).
extend_plan([?(P)|C], E, Cx, S, Counter, [?(P)|C2]) :- !,
    extend_plan(C, E, Cx, S, Counter, C2).
extend_plan([A|C], E, Cx, S, Counter, [A|C2]) :- !,
    context_domain(Cx, D),
    S = sit(State0, I),
    state_after(D, A, State0, State),
    extend_plan(C, E, Cx, sit(State, I), Counter, C2).
extend_plan([], E, Cx, S, Counter, C) :-
    cpp(E, Cx, S, Counter, C).

