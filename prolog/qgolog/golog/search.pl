:- module(qgolog_golog_search,
          [ search_program/4,           % +Domain, +Program, :Options, -Result
            search_best/5,              % +Domain, +Program, :Score, :Options, -Result
            first_execution/4           % +Domain, +Internal, +Values, -Actions
          ]).

/** <module> Offline search for an execution of a program

search_program/4 searches breadth-first from a state (the initial state
unless option state(S) is given), trying the alternatives of the program
in program order and never expanding a configuration (remaining program,
state) twice; programs are compared up to variable renaming.  So the
first execution found is a shortest one (fewest actions) and, among
those, the first in program order.  The search terminates whenever the
reachable configurations are finite.

With option heuristic(H), `call(H, State, Lower)` giving an admissible
lower bound on the actions still needed, the search is iterative
deepening on depth+Lower (IDA*) with a transposition table per iteration
(a configuration already explored in the iteration at the same or a
smaller depth is pruned).  It returns the same execution as the
breadth-first search.

search_best/5 explores everything reachable (breadth-first, within the
bounds) and returns the final configuration of smallest score.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(nb_set)).
:- use_module(library(hashtable)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/progress)).
:- use_module(library(qgolog/golog/program)).
:- use_module(library(qgolog/golog/trans)).

:- meta_predicate
    search_program(+, +, :, -),
    search_best(+, +, 2, :, -).

:- predicate_options(search_program/4, 3,
                     [ max_depth(nonneg), max_nodes(positive_integer),
                       heuristic(callable), state(compound) ]).
:- predicate_options(search_best/5, 4,
                     [ max_depth(nonneg), max_nodes(positive_integer),
                       state(compound), stop_at(any) ]).

%!  search_program(+Domain, +Program, :Options, -Result) is det.
%
%   Result is `found(Actions, FinalState, Stats)`, `no_execution(Stats)`
%   or `bound_reached(Stats)`; Stats is `_{nodes:N, depth:D}` (N
%   configurations expanded, D the deepest depth reached), and for
%   bound_reached also `bound:max_nodes(N)` or `bound:max_depth(D)`.
%   Options:
%
%     - max_depth(+N): no execution longer than N actions (default none)
%     - max_nodes(+N): expand at most N configurations (default none)
%     - heuristic(:H): admissible lower bound, see the module doc
%     - state(+S): start from state S instead of the initial state
%
%   @error domain_error(qgolog_golog_domain, Domain), or errors of the program
%   check (qgolog_golog_program) and of progression (qgolog_golog_progress).

search_program(Domain, Program, Options0, Result) :-
    search_setup(Domain, Program, Options0, IP, Vals0, Options),
    (   option(heuristic(H), Options)
    ->  ida(Domain, IP, Vals0, H, Options, Result)
    ;   bfs(Domain, IP, Vals0, first, Options, Result)
    ).

%!  search_best(+Domain, +Program, :Score, :Options, -Result) is det.
%
%   Explore all configurations reachable by Program (breadth-first,
%   bounded by max_depth/max_nodes) and return the final one whose
%   `call(Score, State, Key)` is smallest in standard order of Key; ties
%   go to fewer actions, then program order.  Result is as for
%   search_program/4; when a bound stopped the exploration but a final
%   configuration was seen, Result is `found/3` with `bound` in Stats.
%   Option stop_at(+Key): stop at the first final configuration whose
%   key is not above Key (in standard order) — when Key is known to be
%   the best possible, this returns the same answer without exploring
%   everything.

search_best(Domain, Program, Score, Options0, Result) :-
    search_setup(Domain, Program, Options0, IP, Vals0, Options),
    (   option(stop_at(StopKey), Options)
    ->  Stop = key(StopKey)
    ;   Stop = none
    ),
    bfs(Domain, IP, Vals0, best(Score, Stop), Options, Result).

%!  first_execution(+Domain, +Internal, +Values, -Actions) is semidet.
%
%   Actions is the first shortest execution of the internal program
%   Internal from value vector Values (for the search/1 construct).

first_execution(Domain, IP, Vals, Actions) :-
    bfs(Domain, IP, Vals, first, [], Result),
    Result = found(Actions, _, _).

search_setup(Domain, Program, M:Options0, IP, Vals0, Options) :-
    must_be(atom, Domain),
    must_be(list, Options0),
    meta_options(is_meta, M:Options0, Options),
    (   option(state(S0), Options)
    ->  (   S0 = state(Domain, Vals0)
        ->  true
        ;   domain_error(state_of(Domain), S0)
        )
    ;   initial_state(Domain, S0),
        state_values(S0, Vals0)
    ),
    bound_option(max_depth, Options),
    bound_option(max_nodes, Options),
    program_internal(Domain, Program, top, IP).

is_meta(heuristic).

bound_option(Name, Options) :-
    Opt =.. [Name, N],
    (   option(Opt, Options)
    ->  (   N == inf
        ->  true
        ;   must_be(nonneg, N)
        )
    ;   true
    ).

bounds(Options, MaxDepth, MaxNodes) :-
    option(max_depth(MaxDepth), Options, inf),
    option(max_nodes(MaxNodes), Options, inf).

                 /*******************************
                 *        BREADTH FIRST         *
                 *******************************/

%   The queue is an open list Front/Tail of n(Id, Program, Values,
%   RevActions, Depth).  Programs are interned per search: Id numbers the
%   program up to variable renaming (a child whose program is a variant of
%   its parent's shares the parent's term and number), so the visited set
%   holds the ground keys Id-Values of every queued node.

bfs(M, IP, Vals0, Mode, Options, Result) :-
    bounds(Options, MaxDepth, MaxNodes),
    empty_nb_set(Set),
    ht_new(Programs),
    intern_program(Programs, IP, Id0),
    add_nb_set(Id0-Vals0, Set, true),
    Front = [n(Id0, IP, Vals0, [], 0)|Tail],
    Ctx = ctx(M, Set-Programs, MaxDepth, MaxNodes, Mode),
    bfs_loop(Front, Tail, Ctx, 0, 0, false, none, Result).

bfs_loop(Front, Tail, Ctx, Count, Depth, Cut, Best, Result) :-
    Front == Tail,
    !,
    Ctx = ctx(M, _, MaxDepth, _, Mode),
    Stats = _{nodes:Count, depth:Depth},
    (   Mode = best(_, _), Best = best(_, Acts, Vals)
    ->  values_state(M, Vals, State),
        (   Cut == true
        ->  Stats1 = Stats.put(bound, max_depth(MaxDepth))
        ;   Stats1 = Stats
        ),
        Result = found(Acts, State, Stats1)
    ;   Cut == true
    ->  Result = bound_reached(Stats.put(bound, max_depth(MaxDepth)))
    ;   Result = no_execution(Stats)
    ).
bfs_loop(_, _, Ctx, Count, Depth, _, Best, Result) :-
    Ctx = ctx(M, _, _, MaxNodes, Mode),
    Count >= MaxNodes,
    !,
    Stats = _{nodes:Count, depth:Depth, bound:max_nodes(MaxNodes)},
    (   Mode = best(_, _), Best = best(_, Acts, Vals)
    ->  values_state(M, Vals, State),
        Result = found(Acts, State, Stats)
    ;   Result = bound_reached(Stats)
    ).
bfs_loop([n(Id, P, Vals, Hist, D)|Front], Tail, Ctx, Count0, Depth0, Cut0, Best0,
         Result) :-
    Ctx = ctx(M, Tables, MaxDepth, _, Mode),
    Count is Count0 + 1,
    Depth is max(Depth0, D),
    (   Mode == first,
        is_final(M, P, Vals)
    ->  reverse(Hist, Acts),
        values_state(M, Vals, State),
        Result = found(Acts, State, _{nodes:Count, depth:Depth})
    ;   best_update(Mode, M, P, Vals, Hist, Best0, Best),
        (   stop_reached(Mode, Best)
        ->  Best = best(_, Acts, BVals),
            values_state(M, BVals, State),
            Result = found(Acts, State, _{nodes:Count, depth:Depth})
        ;   (   D >= MaxDepth
            ->  (   Cut0 == false,
                    can_step(M, P, Vals)
                ->  Cut = true
                ;   Cut = Cut0
                ),
                Tail1 = Tail
            ;   Cut = Cut0,
                program_steps(M, P, Vals, Steps),
                D1 is D + 1,
                enqueue(Steps, M, Tables, Id-P, Vals, Hist, D1, Tail, Tail1)
            ),
            bfs_loop(Front, Tail1, Ctx, Count, Depth, Cut, Best, Result)
        )
    ).

%   The best final configuration so far is as good as the caller said
%   the best can be (option stop_at/1 of search_best/5).
stop_reached(best(_, key(StopKey)), best(Key, _, _)) :-
    Key @=< StopKey.

%   intern_program(+Table, +P, -Id): the number of P up to renaming.

intern_program(Table, P, Id) :-
    variant_sha1(P, Key),
    (   ht_get(Table, Key, Id1)
    ->  Id = Id1
    ;   ht_size(Table, Size),
        Id is Size + 1,
        ht_put(Table, Key, Id)
    ).

best_update(first, _, _, _, _, Best, Best).
best_update(best(Score, _), M, P, Vals, Hist, Best0, Best) :-
    (   is_final(M, P, Vals)
    ->  values_state(M, Vals, State),
        call(Score, State, Key),
        (   Best0 = best(Key0, _, _),
            \+ Key @< Key0
        ->  Best = Best0
        ;   reverse(Hist, Acts),
            Best = best(Key, Acts, Vals)
        )
    ;   Best = Best0
    ).

enqueue([], _, _, _, _, _, _, Tail, Tail).
enqueue([A-P1|Steps], M, Tables, Parent, Vals, Hist, D, Tail0, Tail) :-
    Tables = Set-Programs,
    Parent = PId-P,
    action_id(M, A, AId),
    values_after(M, A, AId, Vals, Vals1),
    (   P1 =@= P
    ->  Id = PId,
        P2 = P
    ;   intern_program(Programs, P1, Id),
        P2 = P1
    ),
    (   add_nb_set(Id-Vals1, Set, true)
    ->  Tail0 = [n(Id, P2, Vals1, [A|Hist], D)|Tail1]
    ;   Tail1 = Tail0
    ),
    enqueue(Steps, M, Tables, Parent, Vals, Hist, D, Tail1, Tail).

                 /*******************************
                 *     ITERATIVE DEEPENING      *
                 *******************************/

%   ida/6: iterations on the bound of depth+H.  The state of a pass is
%   st(Count, Depth, Next, Cut): nodes expanded, deepest depth, smallest
%   f above the bound, whether max_depth cut a node.

ida(M, IP, Vals0, H, Options, Result) :-
    bounds(Options, MaxDepth, MaxNodes),
    values_state(M, Vals0, S0),
    call(H, S0, F0),
    ht_new(HCache),
    Ctx = ictx(M, H-HCache, MaxDepth, MaxNodes),
    ida_loop(F0, IP, Vals0, Ctx, 0, 0, Result).

ida_loop(Bound, IP, Vals0, Ctx, Count0, Depth0, Result) :-
    ht_new(TT),
    Ctx = ictx(M, _, MaxDepth, MaxNodes),
    dfs(n(IP, Vals0, [], 0), Bound, Ctx, TT,
        st(Count0, Depth0, inf, false), st(Count, Depth, Next, Cut), Found),
    Stats = _{nodes:Count, depth:Depth},
    (   Found = found(Acts, Vals)
    ->  values_state(M, Vals, State),
        Result = found(Acts, State, Stats)
    ;   Found == stop
    ->  Result = bound_reached(Stats.put(bound, max_nodes(MaxNodes)))
    ;   Next == inf
    ->  (   Cut == true
        ->  Result = bound_reached(Stats.put(bound, max_depth(MaxDepth)))
        ;   Result = no_execution(Stats)
        )
    ;   ida_loop(Next, IP, Vals0, Ctx, Count, Depth, Result)
    ).

dfs(n(P, Vals, Hist, D), Bound, Ctx, TT, S0, S, Found) :-
    Ctx = ictx(M, H, _, MaxNodes),
    S0 = st(Count0, Depth0, Next0, Cut0),
    lower_bound(H, M, Vals, Lower),
    F is D + Lower,
    (   F > Bound
    ->  Next is min(Next0, F),
        S = st(Count0, Depth0, Next, Cut0),
        Found = none
    ;   variant_sha1(P-Vals, Key),
        (   ht_get(TT, Key, D0),
            D0 =< D
        ->  S = S0,
            Found = none
        ;   Count0 >= MaxNodes
        ->  S = S0,
            Found = stop
        ;   ht_put(TT, Key, D),
            Count is Count0 + 1,
            Depth is max(Depth0, D),
            dfs_expand(P, Vals, Hist, D, Bound, Ctx, TT,
                       st(Count, Depth, Next0, Cut0), S, Found)
        )
    ).

%   lower_bound(+H-Cache, +M, +Vals, -Lower): the heuristic, computed once
%   per state over all iterations.

lower_bound(H-Cache, M, Vals, Lower) :-
    (   ht_get(Cache, Vals, Lower0)
    ->  Lower = Lower0
    ;   values_state(M, Vals, State),
        call(H, State, Lower0),
        must_be(number, Lower0),
        ht_put(Cache, Vals, Lower0),
        Lower = Lower0
    ).

dfs_expand(P, Vals, Hist, D, Bound, Ctx, TT, S0, S, Found) :-
    Ctx = ictx(M, _, MaxDepth, _),
    S0 = st(Count, Depth, Next, Cut0),
    (   is_final(M, P, Vals)
    ->  reverse(Hist, Acts),
        S = S0,
        Found = found(Acts, Vals)
    ;   D >= MaxDepth
    ->  (   can_step(M, P, Vals)
        ->  Cut = true
        ;   Cut = Cut0
        ),
        S = st(Count, Depth, Next, Cut),
        Found = none
    ;   program_steps(M, P, Vals, Steps),
        D1 is D + 1,
        dfs_children(Steps, M, Vals, Hist, D1, Bound, Ctx, TT, S0, S, Found)
    ).

dfs_children([], _, _, _, _, _, _, _, S, S, none).
dfs_children([A-P1|Steps], M, Vals, Hist, D, Bound, Ctx, TT, S0, S, Found) :-
    action_id(M, A, Id),
    values_after(M, A, Id, Vals, Vals1),
    dfs(n(P1, Vals1, [A|Hist], D), Bound, Ctx, TT, S0, S1, Found1),
    (   Found1 == none
    ->  dfs_children(Steps, M, Vals, Hist, D, Bound, Ctx, TT, S1, S, Found)
    ;   S = S1,
        Found = Found1
    ).

%   ---------------------------------------------------------------
%   One step, bounded
%   ---------------------------------------------------------------

%   A domain's rules may recurse without end (a condition `p :- p`
%   passes every check a file gets).  Each step of the search - the
%   transitions of one configuration, or whether it is final - may use
%   at most this many inferences; past it the search stops with
%   qgolog(step_limit(N)) instead of running forever.
step_inference_limit(10000000).

program_steps(M, P, Vals, Steps) :-
    bounded(findall(A-P1, trans(M, P, Vals, A, P1), Steps)).

can_step(M, P, Vals) :-
    bounded(once(trans(M, P, Vals, _, _))).

is_final(M, P, Vals) :-
    bounded(once(final(M, P, Vals))).

bounded(Goal) :-
    step_inference_limit(Limit),
    call_with_inference_limit(Goal, Limit, Result),
    (   Result == inference_limit_exceeded
    ->  throw(error(qgolog(step_limit(Limit)), _))
    ;   true
    ).

:- multifile prolog:message//1.

prolog:message(error(qgolog(step_limit(Limit)), _)) -->
    [ 'One step of the search took more than ~D inferences; '-[Limit],
      'a condition or rule of the domain probably never ends.' ].
