:- module(qgolog_golog_eval,
          [ holds/3,                    % +Domain, +Cond, +State
            fluent_value/4,             % +Domain, +Expr, +State, -Value
            holds_values/3,             % +Domain, +Cond, +Values
            condition_goal/4,           % +Domain, +Cond, +Values, -Goal
            local_goal/3,               % +Domain, +Goal0, -Goal
            rename_local/3,             % +Vars, +Term, -Renamed
            term_substituted/4,         % +Old, +New, +Term0, -Term
            condition_check/2,          % +Domain, +Cond
            domain_goal_safe/2,         % +Domain, +Goal
            bounded_call/2,             % +Domain, +Goal
            sort_values/3,              % +Domain, +Sort, -Values
            missing_predicate/2         % +Culprit, -PI
          ]).

/** <module> Conditions of a domain, evaluated against a state

Conditions are those of IndiGolog's eval/eval_bat.pl, in its order:

    true, false
    know(F)  kwhether(F)           F has a value (is not unknown)
    and(C1, C2)  and([C1, ...])    (C1, C2)
    or(C1, C2)   or([C1, ...])     (C1 ; C2)
    neg(C)  not(C)  \+ C           negation as failure
    impl(C1, C2)  equiv(C1, C2)
    some(V, C)  all(V, C)          V a Prolog variable, an atom (IndiGolog's
                                   atom variables: some(n, light(n) = on)),
                                   a list of them, or (V, Sort)
    Proc                           a procedure proc(Proc, Cond) of the
                                   domain, used as a condition
    Fluent                         a relational fluent: holds if true
    E1 < E2 ... X = Y ... X is E   comparisons with fluents inside
    Goal                           a static predicate of the domain or a
                                   builtin that library(sandbox) proves safe,
                                   with fluents inside its arguments
                                   replaced by their values

`some(n, C)` substitutes the atom `n` in C by a fresh variable exactly as
IndiGolog's `subv/4` does (every subterm `== n`, also inside nested
quantifiers); a Prolog variable is renamed the same way.  This is done
once, when the condition is compiled.  `some((V, Sort), C)` ranges V over
the values of the sort: a list, or the list L of the domain's fact
`Sort(L)`.  `all(V, impl(R, C))` and `all(V, and(R, C))` hold if C holds
for every solution of the range R; `all((V, Sort), C)` if C holds for every
value of the sort.  IndiGolog's main projector has no clause for all/2 with
a plain variable (its all((V,D),P) calls a broken neg/2); QGolog gives
these forms the documented meaning and rejects any other all/2 when the
condition is compiled.

A fluent without a value (no initially/2, or forgotten) is *unknown*:
any atomic condition that needs its value fails (so its negation holds),
as in IndiGolog where the value cannot be found; know(F) and kwhether(F)
test whether F has a value.  kwhether(F) therefore also holds after a
causal law set F (IndiGolog's kwhether looks for a sensing action in the
history instead).

Calls of the domain's own predicates (static predicates, procedures used
as conditions) are bounded: one such call may take at most the number of
inferences of the Prolog flag `qgolog_eval_inferences` (default
10,000,000); past it the evaluation stops with an error naming the
predicate and the flag.  Builtins are checked with library(sandbox) when
the condition is compiled; nothing it refuses is ever called.

Conditions are compiled to Prolog goals over the state's value vector
(condition_goal/4); preconditions and causal laws are compiled once per
ground action (qgolog_golog_laws).  holds/3 and holds_values/3 compile a
ground condition once and keep the compiled clause in the domain module
(`$golog_cond/3`); other conditions are compiled each time.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(sandbox), [safe_goal/1]).
:- use_module(library(qgolog/golog/state)).

:- multifile prolog:message//1.
:- multifile sandbox:safe_primitive/1.

:- create_prolog_flag(qgolog_eval_inferences, 10_000_000,
                      [type(integer), keep(true)]).

%!  holds(+Domain:atom, +Cond, +State) is nondet.
%
%   Cond holds in State.  A Cond whose variables are all quantified
%   (by some/2, all/2) is tested once (semidet); a Cond with free
%   variables enumerates their bindings, as IndiGolog's holds/2 does
%   (`holds(D, f(X) = 3, S)` binds X).

holds(Domain, Cond, State) :-
    state_values(State, Values),
    (   (   ground(Cond)
        ->  true
        ;   condition_free_variables(Cond, [])
        )
    ->  once(holds_values(Domain, Cond, Values))
    ;   holds_values(Domain, Cond, Values)
    ).

%   condition_free_variables(+Cond, -Vars): the variables of Cond outside
%   the variables some/2 and all/2 quantify.  With none, there are no
%   bindings to give, and holds/3 is semidet.

condition_free_variables(Cond, Vars) :-
    free_vars(Cond, Vars0),
    sort(Vars0, Vars1),
    Vars = Vars1.

free_vars(C, [C]) :-
    var(C),
    !.
free_vars(C, Vs) :-
    (   C = some(V, B)
    ;   C = all(V, B)
    ),
    !,
    (   nonvar(V), V = (X, _)
    ->  true
    ;   X = V
    ),
    term_variables(X, Local),
    free_vars(B, Vs0),
    exclude_vars(Vs0, Local, Vs1),
    (   nonvar(V), V = (_, Sort)
    ->  term_variables(Sort, SVs),
        append(SVs, Vs1, Vs)
    ;   Vs = Vs1
    ).
free_vars(C, Vs) :-
    compound(C),
    !,
    C =.. [_|Args],
    maplist(free_vars, Args, Vss),
    append(Vss, Vs).
free_vars(_, []).

%!  holds_values(+Domain, +Cond, +Values) is nondet.
%
%   Cond holds for the value vector Values (all solutions).

holds_values(Domain, Cond, Values) :-
    (   ground(Cond)
    ->  term_hash(Cond, Hash),
        (   Domain:'$golog_cond_known'(Hash, Cond)
        ->  true
        ;   cache_condition(Domain, Hash, Cond)
        ),
        Domain:'$golog_cond'(Hash, Cond, Values)
    ;   condition_goal(Domain, Cond, Values, Goal),
        call(Goal)
    ).

%   Ground conditions of programs (tests, if and while conditions) are
%   compiled once into a clause of the domain module, like the laws;
%   this is a cache of compiled code, not search state.

cache_condition(Domain, Hash, Cond) :-
    condition_goal(Domain, Cond, Values, Goal0),
    local_goal(Domain, Goal0, Goal),
    with_mutex(golog_condition_cache,
               (   Domain:'$golog_cond_known'(Hash, Cond)
               ->  true
               ;   assertz(Domain:('$golog_cond'(Hash, Cond, Values) :- Goal)),
                   assertz(Domain:'$golog_cond_known'(Hash, Cond))
               )).

%!  fluent_value(+Domain, +Expr, +State, -Value) is semidet.
%
%   Value is Expr with its fluents replaced by their values in State;
%   an arithmetic expression is evaluated.  Fails if a fluent of Expr
%   is unknown.

fluent_value(Domain, Expr, State, Value) :-
    state_values(State, Values),
    (   arithmetic_expression(Domain, Expr)
    ->  expr_goal(Expr, Domain, Values, Goal, V),
        call(Goal),
        Value is V
    ;   term_goal(Expr, Domain, Values, Goal, Value),
        call(Goal)
    ).

arithmetic_expression(Domain, Expr) :-
    compound(Expr),
    \+ fluent_term(Domain, Expr, _),
    functor(Expr, N, A),
    current_arithmetic_function(Head),
    functor(Head, N, A),
    !.

%!  local_goal(+Domain, +Goal0, -Goal) is det.
%
%   Goal is Goal0 with the qualifications `Domain:G` dropped, for a
%   clause that is asserted into Domain itself: there they mean the
%   same, and SWI-Prolog refuses clauses that name a temporary module
%   (qgolog_golog_domain:with_domain_from_clauses/4 builds domains in one).

local_goal(Domain, Goal0, Goal) :-
    (   var(Goal0)
    ->  Goal = Goal0
    ;   Goal0 = M:G0, M == Domain
    ->  local_goal(Domain, G0, Goal)
    ;   compound(Goal0)
    ->  compound_name_arguments(Goal0, Name, Args0),
        maplist(local_goal(Domain), Args0, Args),
        compound_name_arguments(Goal, Name, Args)
    ;   Goal = Goal0
    ).

%!  condition_goal(+Domain, +Cond, +Values, -Goal) is det.
%
%   Goal is a Prolog goal that succeeds iff Cond holds for the value
%   vector Values.  Static predicates are called in Domain.
%
%   @error qgolog(all_needs_range(C)), qgolog(bad_condition(C)),
%   qgolog(unknown_condition(PI)), qgolog(unsafe_goal(G, Why)) for a
%   condition that cannot be evaluated.

condition_goal(Domain, Cond, Values, Goal) :-
    cond_goal(Cond, Domain, Values, Goal).

cond_goal(C, M, Vals, G) :-
    var(C),
    !,
    G = qgolog_golog_eval:holds_values(M, C, Vals).
cond_goal(true, _, _, true) :- !.
cond_goal(false, _, _, fail) :- !.
cond_goal(fail, _, _, fail) :- !.
%   '$golog_flag'(F, C): the comparison C, evaluated once for all laws of
%   an action into F (true or false) by qgolog_golog_laws.
cond_goal('$golog_flag'(F, _), _, _, F == true) :- !.
cond_goal(know(F), M, Vals, G) :- !,
    known_goal(F, M, Vals, G).
cond_goal(kwhether(F), M, Vals, G) :- !,
    known_goal(F, M, Vals, G).
cond_goal(and(A, B), M, Vals, (GA, GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(and(L), M, Vals, G) :-
    is_list(L),
    !,
    list_goal(L, and, M, Vals, G).
cond_goal((A, B), M, Vals, G) :- !,
    cond_goal(and(A, B), M, Vals, G).
cond_goal(or(A, B), M, Vals, (GA ; GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(or(L), M, Vals, G) :-
    is_list(L),
    !,
    list_goal(L, or, M, Vals, G).
cond_goal((A ; B), M, Vals, G) :- !,
    cond_goal(or(A, B), M, Vals, G).
cond_goal(neg(A), M, Vals, \+ GA) :- !,
    cond_goal(A, M, Vals, GA).
cond_goal(not(A), M, Vals, G) :- !,
    cond_goal(neg(A), M, Vals, G).
cond_goal(\+ A, M, Vals, G) :- !,
    cond_goal(neg(A), M, Vals, G).
cond_goal(impl(A, B), M, Vals, (\+ GA ; GB)) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(equiv(A, B), M, Vals, ((GA, GB) ; (\+ GA, \+ GB))) :- !,
    cond_goal(A, M, Vals, GA),
    cond_goal(B, M, Vals, GB).
cond_goal(some(V, C), M, Vals, G) :- !,
    some_goal(V, C, M, Vals, G).
cond_goal(all(V, C), M, Vals, G) :- !,
    all_goal(V, C, M, Vals, G).
cond_goal(C, M, Vals, G) :-
    procedure_condition(M, C),
    !,
    G = qgolog_golog_eval:proc_holds(M, C, Vals).
cond_goal(C, M, Vals, G) :-
    comparison(C, Op, L, R),
    !,
    expr_goal(L, M, Vals, GL, VL),
    expr_goal(R, M, Vals, GR, VR),
    Test =.. [Op, VL, VR],
    conj([GL, GR, Test], G).
cond_goal(X is E, M, Vals, G) :- !,
    term_goal(X, M, Vals, GX, VX),
    expr_goal(E, M, Vals, GE, VE),
    conj([GX, GE, VX is VE], G).
cond_goal(C, M, Vals, G) :-
    term_relation(C, Op, L, R),
    !,
    term_goal(L, M, Vals, GL, VL),
    term_goal(R, M, Vals, GR, VR),
    Test =.. [Op, VL, VR],
    conj([GL, GR, Test], G).
cond_goal(C, M, Vals, G) :-
    fluent_term(M, C, _),
    !,
    fluent_goal(C, M, Vals, GF, V),
    conj([GF, V == true], G).
cond_goal(C, M, Vals, G) :-
    callable(C),
    !,
    C =.. [N|Args0],
    maplist(arg_goal(M, Vals), Args0, Gs, Args),
    C1 =.. [N|Args],
    predicate_goal(M, C1, Call),
    append(Gs, [Call], All),
    conj(All, G).
cond_goal(C, _, _, _) :-
    throw(error(qgolog(bad_condition(C)), _)).

list_goal([], and, _, _, true).
list_goal([], or, _, _, fail).
list_goal([C], _, M, Vals, G) :- !,
    cond_goal(C, M, Vals, G).
list_goal([C|Cs], Op, M, Vals, G) :-
    cond_goal(C, M, Vals, G1),
    list_goal(Cs, Op, M, Vals, G2),
    (   Op == and
    ->  G = (G1, G2)
    ;   G = (G1 ; G2)
    ).

%   some/all: the local variable is substituted once, when compiling.

some_goal(V, C, M, Vals, G) :-
    (   V == []
    ->  cond_goal(C, M, Vals, G)
    ;   is_list(V)
    ->  V = [V1|Vs],
        cond_goal(some(V1, some(Vs, C)), M, Vals, G)
    ;   sort_binder(V, X, Sort)
    ->  sort_known(M, Sort),
        local_substituted(X, O, C, C1),
        cond_goal(C1, M, Vals, G1),
        G = ( qgolog_golog_eval:sort_values(M, Sort, L),
              member(O, L),
              G1 )
    ;   local_substituted(V, _, C, C1),
        cond_goal(C1, M, Vals, G)
    ).

all_goal(V, C, M, Vals, G) :-
    (   V == []
    ->  cond_goal(C, M, Vals, G)
    ;   is_list(V)
    ->  V = [V1|Vs],
        cond_goal(all(V1, all(Vs, C)), M, Vals, G)
    ;   sort_binder(V, X, Sort)
    ->  sort_known(M, Sort),
        local_substituted(X, O, C, C1),
        cond_goal(C1, M, Vals, G1),
        G = ( qgolog_golog_eval:sort_values(M, Sort, L),
              forall(member(O, L), G1) )
    ;   local_substituted(V, _, C, C1),
        (   all_range(C1, R, B)
        ->  cond_goal(R, M, Vals, GR),
            cond_goal(B, M, Vals, GB),
            G = forall(GR, GB)
        ;   throw(error(qgolog(all_needs_range(all(V, C))), _))
        )
    ).

sort_binder(V, X, Sort) :-
    nonvar(V),
    V = (X, Sort),
    (   var(Sort)
    ->  true
    ;   is_list(Sort)
    ->  true
    ;   atom(Sort)
    ->  true
    ;   throw(error(qgolog(unknown_sort(Sort)), _))
    ).

%   A sort named in a condition must be a list or a fact of the domain.

sort_known(M, Sort) :-
    (   var(Sort)
    ->  true
    ;   is_list(Sort)
    ->  true
    ;   M:'$golog_static'(Sort, 1)
    ->  true
    ;   throw(error(qgolog(unknown_sort(Sort)), _))
    ).

%   local_substituted(+V, ?New, +C, -C1): V is the quantified variable (a
%   Prolog variable or IndiGolog's atom), C1 is C with it replaced by New.

local_substituted(V, New, C, C1) :-
    term_substituted(V, New, C, C1).

%!  term_substituted(+Old, +New, +Term0, -Term) is det.
%
%   Term is Term0 with every subterm `== Old` replaced by New, IndiGolog's
%   subv/4: a variable of Term0 is replaced only if it is Old itself, and
%   Term0 is compared with Old before its arguments are (so a compound
%   Old is replaced as a whole).  This is what pi(n, P), some(n, C) and
%   all(n, C) mean for an atom n.

term_substituted(Old, New, T0, T) :-
    (   T0 == Old
    ->  T = New
    ;   var(T0)
    ->  T = T0
    ;   compound(T0)
    ->  compound_name_arguments(T0, F, Args0),
        maplist(term_substituted(Old, New), Args0, Args),
        compound_name_arguments(T, F, Args)
    ;   T = T0
    ).

all_range(and(R, B), R, B).
all_range(impl(R, B), R, B).
all_range((R, B), R, B).

comparison(L < R, <, L, R).
comparison(L > R, >, L, R).
comparison(L =< R, =<, L, R).
comparison(L >= R, >=, L, R).
comparison(L =:= R, =:=, L, R).
comparison(L =\= R, =\=, L, R).

term_relation(L = R, =, L, R).
term_relation(L \= R, \=, L, R).
term_relation(L == R, ==, L, R).
term_relation(L \== R, \==, L, R).

%!  rename_local(+V, +C, -C1) is det.
%
%   C1 is C with the variables of V fresh and all other variables shared
%   (the local variable of pi in qgolog_golog_trans).

rename_local(V, C, C1) :-
    term_variables(V, Local),
    term_variables(C, All),
    exclude_vars(All, Local, Outer),
    copy_term(Outer+C, Outer1+C1),
    Outer1 = Outer.

exclude_vars([], _, []).
exclude_vars([X|Xs], Local, Out) :-
    (   member(Y, Local), Y == X
    ->  Out = Out1
    ;   Out = [X|Out1]
    ),
    exclude_vars(Xs, Local, Out1).

                 /*******************************
                 *   PROCEDURES AS CONDITIONS   *
                 *******************************/

procedure_condition(M, C) :-
    callable(C),
    functor(C, N, A),
    M:'$golog_proc_functor'(N, A).

%   proc_holds(+M, +Call, +Vals): the procedure Call used as a condition,
%   IndiGolog's holds(P, H) :- proc(P, P1), !, ...  (the first clause
%   whose head matches; a ground Call is tested once).

:- public proc_holds/3.

proc_holds(M, C, Vals) :-
    (   bounded_call(M, proc(C, Body))
    ->  (   ground(C)
        ->  once(bounded_call(M, qgolog_golog_eval:holds_values(M, Body, Vals)))
        ;   bounded_call(M, qgolog_golog_eval:holds_values(M, Body, Vals))
        )
    ).

                 /*******************************
                 *     PREDICATES AND SORTS     *
                 *******************************/

%   predicate_goal(+M, +Goal, -Call): Call runs Goal, a static predicate
%   of the domain (bounded) or a builtin proved safe by library(sandbox).

predicate_goal(M, G, Call) :-
    functor(G, N, A),
    (   M:'$golog_static'(N, A)
    ->  Call = qgolog_golog_eval:bounded_call(M, G)
    ;   domain_goal_safe(M, G),
        Call = M:G
    ).

%!  domain_goal_safe(+Domain, +Goal) is det.
%
%   Goal, called in Domain, is proved safe by library(sandbox).
%
%   @error qgolog(unsafe_goal(Goal, Why)) if it is not;
%   qgolog(unknown_condition(PI)) if Goal is no predicate at all.

domain_goal_safe(M, G) :-
    functor(G, N, A),
    (   M:'$golog_safe_pred'(N, A)
    ->  true
    ;   functor(G0, N, A),
        catch(safe_goal(M:G0), _, fail)
    ->  assertz(M:'$golog_safe_pred'(N, A))
    ;   catch(safe_goal(M:G), E, true)
    ->  (   var(E)
        ->  true
        ;   sandbox_refusal(E, G, What),
            throw(error(qgolog(What), _))
        )
    ;   throw(error(qgolog(unsafe_goal(G, not_proved)), _))
    ).

sandbox_refusal(error(existence_error(procedure, PI0), _), G, What) :- !,
    missing_predicate(PI0, PI),
    (   functor(G, N, A), PI == N/A
    ->  What = unknown_condition(PI)
    ;   What = unknown_predicate(PI)
    ).
sandbox_refusal(error(instantiation_error, _), _, variable_goal) :- !.
sandbox_refusal(error(permission_error(call, sandboxed, Culprit), _), G,
                unsafe_goal(G, Culprit)) :- !.
sandbox_refusal(error(Formal, _), G, unsafe_goal(G, Formal)) :- !.
sandbox_refusal(E, G, unsafe_goal(G, E)).

%!  missing_predicate(+Culprit, -PI) is det.
%
%   PI is the predicate indicator of the missing predicate a sandbox
%   existence error names (as M:N/A or as a goal).

missing_predicate(PI0, PI) :-
    strip_module(PI0, _, PI1),
    (   PI1 = N/A
    ->  PI = N/A
    ;   callable(PI1)
    ->  functor(PI1, N, A),
        PI = N/A
    ;   PI = PI1
    ).

%!  sort_values(+Domain, +Sort, -Values:list) is det.
%
%   Values of a sort, as IndiGolog's getdomain/2: Sort itself if it is a
%   list, else the list L of the domain's fact Sort(L) (color([red,
%   blue]) declares the sort color).
%
%   @error qgolog(unknown_sort(Sort)) if Sort is neither.

sort_values(M, Sort, L) :-
    (   is_list(Sort)
    ->  L = Sort
    ;   atom(Sort),
        M:'$golog_static'(Sort, 1)
    ->  G =.. [Sort, L0],
        (   once(bounded_call(M, G))
        ->  L = L0
        ;   throw(error(qgolog(unknown_sort(Sort)), _))
        )
    ;   throw(error(qgolog(unknown_sort(Sort)), _))
    ).

%!  bounded_call(+Domain, +Goal) is nondet.
%
%   Call Domain:Goal, a predicate of the domain, with at most the inferences of
%   the flag `qgolog_eval_inferences` for each solution.
%
%   @error qgolog(eval_exhausted(Goal, Limit)) past the limit.

bounded_call(M, Goal) :-
    current_prolog_flag(qgolog_eval_inferences, Limit),
    call_with_inference_limit(M:Goal, Limit, R),
    (   R == inference_limit_exceeded
    ->  strip_module(Goal, _, G),
        throw(error(qgolog(eval_exhausted(G, Limit)), _))
    ;   true
    ).

                 /*******************************
                 *   FLUENTS INSIDE ARGUMENTS   *
                 *******************************/

arg_goal(M, Vals, A, G, V) :-
    term_goal(A, M, Vals, G, V).

%   expr_goal(+Expr, +M, +Vals, -Goal, -Value): Value is Expr with fluents
%   replaced, for arithmetic.

expr_goal(E, _, _, true, E) :-
    ( var(E) ; number(E) ),
    !.
expr_goal(E, M, Vals, G, V) :-
    fluent_term(M, E, _),
    !,
    fluent_goal(E, M, Vals, G, V).
expr_goal(E, M, Vals, G, V) :-
    compound(E),
    !,
    E =.. [N|Args],
    maplist(expr_arg(M, Vals), Args, Gs, Vs),
    V =.. [N|Vs],
    conj(Gs, G).
expr_goal(E, _, _, true, E).

expr_arg(M, Vals, A, G, V) :-
    expr_goal(A, M, Vals, G, V).

%   term_goal(+Term, +M, +Vals, -Goal, -Value): Value is Term with fluents
%   replaced by their values (no arithmetic).

term_goal(T, _, _, true, T) :-
    \+ compound(T),
    \+ atom(T),
    !.
term_goal(T, M, Vals, G, V) :-
    fluent_term(M, T, _),
    !,
    fluent_goal(T, M, Vals, G, V).
term_goal(T, M, Vals, G, V) :-
    compound(T),
    !,
    T =.. [N|Args],
    maplist(arg_goal(M, Vals), Args, Gs, Vs),
    V =.. [N|Vs],
    conj(Gs, G).
term_goal(T, _, _, true, T).

%   fluent_goal(+F, +M, +Vals, -Goal, -Value): the value of fluent term F;
%   Goal fails if F is unknown.  A ground fluent of the value vector is
%   resolved to its index now; the unknown check is left out for the
%   fluents that always have a value.

fluent_goal(F, M, Vals, G, V) :-
    F =.. [N|Args0],
    maplist(arg_goal(M, Vals), Args0, Gs, Args),
    F1 =.. [N|Args],
    conj(Gs, GA),
    (   GA == true,
        ground(F1),
        M:'$golog_fluent'(F1, I)
    ->  (   M:'$golog_maybe_unknown'(I)
        ->  unknown_value(U),
            G = (arg(I, Vals, V), V \== U)
        ;   G = arg(I, Vals, V)
        )
    ;   conj([GA, qgolog_golog_state:fluent_value_in(M, F1, Vals, V)], G)
    ).

known_goal(F, M, Vals, G) :-
    (   fluent_term(M, F, _)
    ->  fluent_goal(F, M, Vals, G, _)
    ;   throw(error(qgolog(not_a_fluent(F)), _))
    ).

fluent_term(M, T, Kind) :-
    callable(T),
    functor(T, N, A),
    M:'$golog_fluent_functor'(N, A, Kind).

conj(Gs0, G) :-
    exclude(==(true), Gs0, Gs),
    conj_(Gs, G).

conj_([], true).
conj_([G], G) :- !.
conj_([G|Gs], (G, G1)) :-
    conj_(Gs, G1).

%!  condition_check(+Domain, +Cond) is det.
%
%   Check Cond when it is read (a law or precondition of a domain file,
%   a test of a program): it compiles, so every atom is a construct, a
%   fluent, a procedure, a static predicate of Domain or a builtin that
%   library(sandbox) proves safe, and every all/2 has a range.
%
%   @error the errors of condition_goal/4.

condition_check(M, C) :-
    \+ \+ condition_goal(M, C, _, _).

prolog:message(error(qgolog(all_needs_range(C)), _)) -->
    [ 'The condition ~p needs a range: write all(V, impl(Range, C)), all(V, and(Range, C)) or all((V, Sort), C).'-[C] ].
prolog:message(error(qgolog(unknown_condition(PI)), _)) -->
    [ '~q in a condition is neither a fluent, a construct, a procedure nor a predicate of the domain.'-[PI] ].
prolog:message(error(qgolog(bad_condition(C)), _)) -->
    [ '~p is not a condition.'-[C] ].
prolog:message(error(qgolog(not_a_fluent(F)), _)) -->
    [ 'know/1 and kwhether/1 need a fluent, and ~p is not one.'-[F] ].
prolog:message(error(qgolog(unknown_sort(S)), _)) -->
    [ '~p is not a sort: write a list or a fact ~p([Value, ...]).'-[S, S] ].
prolog:message(error(qgolog(eval_exhausted(G, Limit)), _)) -->
    { functor(G, N, A) },
    [ 'Evaluating ~q (~p) took more than ~D inferences: the rule loops or is very large; raise the limit with the Prolog flag qgolog_eval_inferences.'-[N/A, G, Limit] ].
prolog:message(error(qgolog(unsafe_goal(G, Why)), _)) -->
    unsafe_why(G, Why).
prolog:message(error(qgolog(unknown_predicate(PI)), _)) -->
    [ 'The domain calls ~q, which it does not define.'-[PI] ].
prolog:message(error(qgolog(variable_goal), _)) -->
    [ 'A domain may not call a variable (call/1 of data); library(sandbox) cannot prove that safe.' ].

unsafe_why(G, not_proved) --> !,
    [ 'library(sandbox) does not prove ~p safe, so the domain may not call it.'-[G] ].
unsafe_why(G, Culprit) -->
    { callable(Culprit), Culprit \= error(_, _) }, !,
    { strip_module(Culprit, _, C), functor(C, N, A) },
    [ 'library(sandbox) refuses ~p (it calls ~q), so the domain may not call it.'-[G, N/A] ].
unsafe_why(G, Why) -->
    [ 'library(sandbox) refuses ~p (~p), so the domain may not call it.'-[G, Why] ].

%   sort_values/3 calls only the domain's own sort facts, bounded.
sandbox:safe_primitive(qgolog_golog_eval:sort_values(_, _, _)).
