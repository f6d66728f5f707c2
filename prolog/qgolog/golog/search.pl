:- module(qgolog_golog_search,
          [ search_program/4,           % +Domain, +Program, :Options, -Result
            search_best/5,              % +Domain, +Program, :Score, :Options, -Result
            shortest_path/5             % +Context, +Internal, +Bound, +Sit, -Path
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

The search expands configurations by their *acting* steps: the actions
reachable after any tests and choices (qgolog_golog_trans:action_steps/4,
a test is a transition of its own but costs no depth), and a
configuration is final when it may end after tests only.  So depth
counts actions.  The order of solutions is the `offline` semantics of
qgolog_golog_trans (sequences, stars and procedures in the plain
interpreter's order, as QGolog's search always had them), so that a star
does not double the configurations.

shortest_path/5 is the program construct shortest/1,2 (QGolog's own):
the same search from a situation of a run, giving the path to follow.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(option)).
:- use_module(library(nb_set)).
:- use_module(library(hashtable)).
:- use_module(library(qgolog/golog/state)).
:- use_module(library(qgolog/golog/eval)).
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
    search_setup(Domain, Program, Options0, Cx, IP, S0, Options),
    bounds(Options, Bounds),
    (   option(heuristic(H), Options)
    ->  ida(Cx, IP, S0, state_heuristic(H), Bounds, Result0)
    ;   bfs(Cx, IP, S0, first, Bounds, Result0)
    ),
    user_result(Result0, Result).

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
    search_setup(Domain, Program, Options0, Cx, IP, S0, Options),
    bounds(Options, Bounds),
    (   option(stop_at(StopKey), Options)
    ->  Stop = key(StopKey)
    ;   Stop = none
    ),
    bfs(Cx, IP, S0, best(Score, Stop), Bounds, Result0),
    user_result(Result0, Result).

%!  shortest_path(+Context, +Internal, +Bound, +Sit, -Path) is semidet.
%
%   Path is the first shortest execution of the internal program
%   Internal from situation Sit (the construct shortest/1,2), as a list
%   `c(S, Step, P1, S1)` of its acting steps (configuration before, step,
%   configuration after) ending with `c(S, final, P, S)`.  Bound is
%   `none` (breadth-first) or `bound(N, C)`: C holds with N bound to an
%   admissible lower bound on the actions still needed (iterative
%   deepening on depth + N).  Fails when there is no execution.
%
%   @error qgolog(search_bound(shortest, max_nodes(N))) when more than
%   the context's max_nodes configurations were expanded.

shortest_path(Cx0, IP, Bound, S0, Path) :-
    context_max_nodes(Cx0, MaxNodes),
    offline_context(Cx0, Cx),
    Bounds = bounds(inf, MaxNodes),
    (   Bound = bound(N, C)
    ->  ida(Cx, IP, S0, condition_bound(Cx, N, C), Bounds, Result)
    ;   bfs(Cx, IP, S0, first, Bounds, Result)
    ),
    (   Result = found(Hist, P, S, _)
    ->  reverse(Hist, Entries),
        entries_path(Entries, S0, Path0, S, P),
        Path = Path0
    ;   Result = bound_reached(Stats),
        Stats.bound = max_nodes(_)
    ->  throw(error(qgolog(search_bound(shortest, max_nodes(MaxNodes))), _))
    ;   fail
    ).

context_max_nodes(Cx, MaxNodes) :-
    arg(3, Cx, limits(MaxNodes, _)).

offline_context(Cx0, Cx) :-
    context_domain(Cx0, D),
    context_max_nodes(Cx0, MaxNodes),
    run_context(D, offline, [max_nodes(MaxNodes)], Cx).

entries_path([], S, [c(S, final, P, S)], S, P).
entries_path([Step-P1-S1|Es], S, [c(S, Step, P1, S1)|Path], SF, PF) :-
    entries_path(Es, S1, Path, SF, PF).

%   The results of the core search carry the reversed history of
%   Step-Program-Situation entries and the final configuration.
user_result(found(Hist, _, S, Stats), found(Actions, State, Stats)) :-
    !,
    reverse(Hist, Entries),
    pairs_steps(Entries, Steps),
    steps_actions(Steps, Actions),
    situation_state(S, State).
user_result(Result, Result).

pairs_steps([], []).
pairs_steps([Step-_-_|Es], [Step|Steps]) :-
    pairs_steps(Es, Steps).

search_setup(Domain, Program, M:Options0, Cx, IP, Sit0, Options) :-
    must_be(atom, Domain),
    must_be(list, Options0),
    meta_options(is_meta, M:Options0, Options),
    (   option(state(S0), Options)
    ->  (   state_domain(S0, D0),
            D0 == Domain
        ->  true
        ;   domain_error(state_of(Domain), S0)
        )
    ;   initial_state(Domain, S0)
    ),
    bound_option(max_depth, Options),
    bound_option(max_nodes, Options),
    run_context(Domain, offline, [], Cx),
    initial_situation(Domain, S0, Sit0),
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

bounds(Options, bounds(MaxDepth, MaxNodes)) :-
    option(max_depth(MaxDepth), Options, inf),
    option(max_nodes(MaxNodes), Options, inf).

%   Lower bounds: the caller's heuristic on the state, or a condition of
%   the domain that binds N (shortest/2).
state_heuristic(H, Sit, Lower) :-
    situation_state(Sit, State),
    call(H, State, Lower).

condition_bound(Cx, N, C, Sit, Lower) :-
    context_domain(Cx, D),
    situation_state(Sit, State),
    copy_term(N-C, N1-C1),
    (   holds(D, C1, State),
        number(N1)
    ->  Lower = N1
    ;   throw(error(qgolog(no_lower_bound(N^C)), _))
    ).

                 /*******************************
                 *        BREADTH FIRST         *
                 *******************************/

%   The queue is an open list Front/Tail of n(Id, Program, Sit, Hist,
%   Depth).  Programs are interned per search: Id numbers the program up
%   to variable renaming (a child whose program is a variant of its
%   parent's shares the parent's term and number), so the visited set
%   holds the ground keys Id-Sit of every queued node.

bfs(Cx, IP, S0, Mode, bounds(MaxDepth, MaxNodes), Result) :-
    empty_nb_set(Set),
    ht_new(Programs),
    intern_program(Programs, IP, Id0),
    add_nb_set(Id0-S0, Set, true),
    Front = [n(Id0, IP, S0, [], 0)|Tail],
    Ctx = ctx(Cx, Set-Programs, MaxDepth, MaxNodes, Mode),
    bfs_loop(Front, Tail, Ctx, 0, 0, false, none, Result).

bfs_loop(Front, Tail, Ctx, Count, Depth, Cut, Best, Result) :-
    Front == Tail,
    !,
    Ctx = ctx(_, _, MaxDepth, _, Mode),
    Stats = _{nodes:Count, depth:Depth},
    (   Mode = best(_, _), Best = best(_, Hist, P, S)
    ->  (   Cut == true
        ->  Stats1 = Stats.put(bound, max_depth(MaxDepth))
        ;   Stats1 = Stats
        ),
        Result = found(Hist, P, S, Stats1)
    ;   Cut == true
    ->  Result = bound_reached(Stats.put(bound, max_depth(MaxDepth)))
    ;   Result = no_execution(Stats)
    ).
bfs_loop(_, _, Ctx, Count, Depth, _, Best, Result) :-
    Ctx = ctx(_, _, _, MaxNodes, Mode),
    Count >= MaxNodes,
    !,
    Stats = _{nodes:Count, depth:Depth, bound:max_nodes(MaxNodes)},
    (   Mode = best(_, _), Best = best(_, Hist, P, S)
    ->  Result = found(Hist, P, S, Stats)
    ;   Result = bound_reached(Stats)
    ).
bfs_loop([n(Id, P, S, Hist, D)|Front], Tail, Ctx, Count0, Depth0, Cut0, Best0,
         Result) :-
    Ctx = ctx(Cx, Tables, MaxDepth, _, Mode),
    Count is Count0 + 1,
    Depth is max(Depth0, D),
    (   Mode == first,
        bounded(final_closure(Cx, P, S))
    ->  Result = found(Hist, P, S, _{nodes:Count, depth:Depth})
    ;   best_update(Mode, Cx, P, S, Hist, Best0, Best),
        (   stop_reached(Mode, Best)
        ->  Best = best(_, BHist, BP, BS),
            Result = found(BHist, BP, BS, _{nodes:Count, depth:Depth})
        ;   (   D >= MaxDepth
            ->  (   Cut0 == false,
                    bounded(action_steps(Cx, P, S, [_|_]))
                ->  Cut = true
                ;   Cut = Cut0
                ),
                Tail1 = Tail
            ;   Cut = Cut0,
                bounded(action_steps(Cx, P, S, Steps)),
                D1 is D + 1,
                enqueue(Steps, Tables, Id-P, Hist, D1, Tail, Tail1)
            ),
            bfs_loop(Front, Tail1, Ctx, Count, Depth, Cut, Best, Result)
        )
    ).

%   The best final configuration so far is as good as the caller said
%   the best can be (option stop_at/1 of search_best/5).
stop_reached(best(_, key(StopKey)), best(Key, _, _, _)) :-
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
best_update(best(Score, _), Cx, P, S, Hist, Best0, Best) :-
    (   bounded(final_closure(Cx, P, S))
    ->  situation_state(S, State),
        call(Score, State, Key),
        (   Best0 = best(Key0, _, _, _),
            \+ Key @< Key0
        ->  Best = Best0
        ;   Best = best(Key, Hist, P, S)
        )
    ;   Best = Best0
    ).

enqueue([], _, _, _, _, Tail, Tail).
enqueue([Step-P1-S1|Steps], Tables, Parent, Hist, D, Tail0, Tail) :-
    Tables = Set-Programs,
    Parent = PId-P,
    (   P1 =@= P
    ->  Id = PId,
        P2 = P
    ;   intern_program(Programs, P1, Id),
        P2 = P1
    ),
    (   add_nb_set(Id-S1, Set, true)
    ->  Tail0 = [n(Id, P2, S1, [Step-P2-S1|Hist], D)|Tail1]
    ;   Tail1 = Tail0
    ),
    enqueue(Steps, Tables, Parent, Hist, D, Tail1, Tail).

                 /*******************************
                 *     ITERATIVE DEEPENING      *
                 *******************************/

%   ida/6: iterations on the bound of depth+H.  The state of a pass is
%   st(Count, Depth, Next, Cut): nodes expanded, deepest depth, smallest
%   f above the bound, whether max_depth cut a node.

ida(Cx, IP, S0, H, bounds(MaxDepth, MaxNodes), Result) :-
    call(H, S0, F0),
    ht_new(HCache),
    Ctx = ictx(Cx, H-HCache, MaxDepth, MaxNodes),
    ida_loop(F0, IP, S0, Ctx, 0, 0, Result).

ida_loop(Bound, IP, S0, Ctx, Count0, Depth0, Result) :-
    ht_new(TT),
    Ctx = ictx(_, _, MaxDepth, MaxNodes),
    dfs(n(IP, S0, [], 0), Bound, Ctx, TT,
        st(Count0, Depth0, inf, false), st(Count, Depth, Next, Cut), Found),
    Stats = _{nodes:Count, depth:Depth},
    (   Found = found(Hist, P, S)
    ->  Result = found(Hist, P, S, Stats)
    ;   Found == stop
    ->  Result = bound_reached(Stats.put(bound, max_nodes(MaxNodes)))
    ;   Next == inf
    ->  (   Cut == true
        ->  Result = bound_reached(Stats.put(bound, max_depth(MaxDepth)))
        ;   Result = no_execution(Stats)
        )
    ;   ida_loop(Next, IP, S0, Ctx, Count, Depth, Result)
    ).

dfs(n(P, S, Hist, D), Bound, Ctx, TT, S0, St, Found) :-
    Ctx = ictx(_, H, _, MaxNodes),
    S0 = st(Count0, Depth0, Next0, Cut0),
    lower_bound(H, S, Lower),
    F is D + Lower,
    (   F > Bound
    ->  Next is min(Next0, F),
        St = st(Count0, Depth0, Next, Cut0),
        Found = none
    ;   variant_sha1(P-S, Key),
        (   ht_get(TT, Key, D0),
            D0 =< D
        ->  St = S0,
            Found = none
        ;   Count0 >= MaxNodes
        ->  St = S0,
            Found = stop
        ;   ht_put(TT, Key, D),
            Count is Count0 + 1,
            Depth is max(Depth0, D),
            dfs_expand(P, S, Hist, D, Bound, Ctx, TT,
                       st(Count, Depth, Next0, Cut0), St, Found)
        )
    ).

%   lower_bound(+H-Cache, +Sit, -Lower): the heuristic, computed once
%   per situation over all iterations.

lower_bound(H-Cache, S, Lower) :-
    (   ht_get(Cache, S, Lower0)
    ->  Lower = Lower0
    ;   call(H, S, Lower0),
        must_be(number, Lower0),
        ht_put(Cache, S, Lower0),
        Lower = Lower0
    ).

dfs_expand(P, S, Hist, D, Bound, Ctx, TT, S0, St, Found) :-
    Ctx = ictx(Cx, _, MaxDepth, _),
    S0 = st(Count, Depth, Next, Cut0),
    (   bounded(final_closure(Cx, P, S))
    ->  St = S0,
        Found = found(Hist, P, S)
    ;   D >= MaxDepth
    ->  (   bounded(action_steps(Cx, P, S, [_|_]))
        ->  Cut = true
        ;   Cut = Cut0
        ),
        St = st(Count, Depth, Next, Cut),
        Found = none
    ;   bounded(action_steps(Cx, P, S, Steps)),
        D1 is D + 1,
        dfs_children(Steps, Hist, D1, Bound, Ctx, TT, S0, St, Found)
    ).

dfs_children([], _, _, _, _, _, St, St, none).
dfs_children([Step-P1-S1|Steps], Hist, D, Bound, Ctx, TT, S0, St, Found) :-
    dfs(n(P1, S1, [Step-P1-S1|Hist], D), Bound, Ctx, TT, S0, St1, Found1),
    (   Found1 == none
    ->  dfs_children(Steps, Hist, D, Bound, Ctx, TT, St1, St, Found)
    ;   St = St1,
        Found = Found1
    ).

%   One step of a search - the acting transitions of a configuration, or
%   whether it may end - may use at most this many inferences: a
%   declaration with endlessly many actions, or a rule that never ends,
%   is stopped there with qgolog(step_limit(N)).
step_inference_limit(10000000).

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
      'a declaration has endlessly many actions or a rule of the domain never ends.' ].
prolog:message(error(qgolog(no_lower_bound(B)), _)) -->
    [ 'The lower bound ~p of shortest/2 gave no number.'-[B] ].
