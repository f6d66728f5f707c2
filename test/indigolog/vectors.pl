/*  The IndiGolog test vectors: which program of which domain file is run,
    under which interpreter, with which sensing outcomes and exogenous events.

    vector(Id, DomainFile, Proc, Interpreters, Options)
        Id.main.expected / Id.vanilla.expected hold what the run prints,
        one action per line (write/1), after comment lines starting with
        `%`, one of which is `% status: ended` or `% status: no_execution`.
        Options: sensing(File) (outcomes, one term per line), exog(File)
        (lines `after(N, Action).`: the exogenous Action happens after the
        Nth executed action).
    documented(Id, Interpreter, Actions, Status, Why)
        IndiGolog is plainly broken on this run (KNOWN_DIFFERENCES.md):
        the expected file holds what its documentation means, not what it
        prints; the recorder keeps what it prints in the file's header.

    Files are relative to test/indigolog/.  Regenerate the expected files
    from a real IndiGolog with support/record_vectors.pl.
*/

:- discontiguous vector/5.

% my elevator, built as IndiGolog's shipped simple elevator
vector(lift_basic, 'lift.pl', control(basic), [main, vanilla], []).
vector(lift_smart, 'lift.pl', control(smart), [main, vanilla], []).
vector(lift_dumb,  'lift.pl', control(dumb),  [main, vanilla], []).

% ConGolog with interrupts and exogenous events
vector(robot,   'reactive.pl', control(robot),   [main, vanilla], [exog('robot.exog')]).
vector(robot_quiet, 'reactive.pl', control(robot), [main, vanilla], []).
vector(suppose, 'reactive.pl', control(suppose), [main, vanilla], []).
vector(replan,    'reactive.pl', control(replan),    [main, vanilla], [exog('fire_on_the_way.exog')]).
vector(replan_ok, 'reactive.pl', control(replan_ok), [main, vanilla], [exog('fire_on_the_way.exog')]).
vector(until_fire, 'reactive.pl', control(until_fire), [main, vanilla], [exog('fire.exog')]).

% plain Golog (what QGolog ran before issue 10)
vector(plain_main,      'plain.pl', main,      [main, vanilla], []).
vector(plain_recursive, 'plain.pl', recursive, [main, vanilla], []).
vector(plain_stuck,     'plain.pl', stuck,     [main, vanilla], []).

% causal_val/4, the paper's name of causes_val/4
vector(paper_names, 'paper_names.pl', main, [main, vanilla], [paper_names]).

% program constructs (constructs.pl)
vector(Id, 'constructs.pl', p(C), Modes, []) :-
    construct(C, Modes),
    atom_concat(c_, C, Id).

construct(seq,                  [main, vanilla]).
construct(seq_improper,         [main, vanilla]).
construct(seq_empty,            [main, vanilla]).
construct(test,                 [main, vanilla]).
construct(test_fails,           [main, vanilla]).
construct(ndet,                 [main, vanilla]).
construct(ndet_commits,         [main, vanilla]).
construct(pi_var,               [main, vanilla]).
construct(pi_atom,              [main, vanilla]).
construct(pi_atom_not_in_procs, [main, vanilla]).
construct(pi_list,              [main]).
construct(pi_sort,              [main]).
construct(star,                 [main, vanilla]).
construct(star_search,          [main]).          % vanilla: its search never ends
construct(if,                   [main, vanilla]).
construct(while,                [main, vanilla]).
construct(for,                  [main]).
construct(for_sort,             [main]).
construct(conc,                 [main, vanilla]).
construct(pconc,                [main, vanilla]).
construct(iconc,                [main, vanilla]).
construct(rconc,                [main]).
construct(rconc_list,           [main]).
construct(rrobin,               [main]).
construct(atomic,               [main]).
construct(wndet,                [main]).
construct(wndet_search,         [main]).
construct(ndet_search,          [main, vanilla]).
construct(rndet,                [main]).
construct(rpi,                  [main]).
construct(rpi_sort,             [main]).
construct(gexec,                [main]).
construct(achieve,              [main]).
construct(search,               [main, vanilla]).
construct(search_first,         [main, vanilla]).
construct(search_message,       [main]).
construct(search_message_empty, [main]).
construct(commit,               [main]).
construct(no_commit,            [main, vanilla]).
construct(searchc,              [main]).
construct(wait,                 [main]).
construct(some_atom,            [main, vanilla]).
construct(all_atom,             [main]).
construct(or_and_lists,         [main, vanilla]).
construct(impl,                 [main]).
construct(neg_proc,             [main, vanilla]).
construct(fluent_arg,           [main, vanilla]).
construct(abort,                [main]).
construct(abort_process,        [main]).

% the main interpreter's basic action theories (bat.pl)
vector(Id, 'bat.pl', q(C), [main], []) :-
    member(C, [rel, causes_false, unknown, some_sort, pi_sort, done, cache, all_sort]),
    atom_concat(b_, C, Id).

% sensing
vector(s_door_open,   'sensing.pl', s(door),     [main], [sensing('open.sensing')]).
vector(s_door_closed, 'sensing.pl', s(door),     [main], [sensing('closed.sensing')]).
vector(s_thermo_hot,  'sensing.pl', s(thermo),   [main], [sensing('hot.sensing')]).
vector(s_thermo_mild, 'sensing.pl', s(thermo),   [main], [sensing('mild.sensing')]).
vector(s_know,        'sensing.pl', s(know),     [main], [sensing('open.sensing')]).
vector(s_kwhether,    'sensing.pl', s(kwhether), [main], [sensing('open.sensing')]).
vector(s_case,        'sensing.pl', s(case),     [main], [sensing('open.sensing')]).
vector(sp_once,       'sensing_plain.pl', once,       [main, vanilla], [sensing('knock_twice.sensing')]).
vector(sp_until_open, 'sensing_plain.pl', until_open, [main, vanilla], [sensing('knock_twice.sensing')]).

% --- where IndiGolog is broken: what its documentation means -------------
documented(c_pi_var, main, ['say(3)'], ended,
           "pi(V, E) with a Prolog variable V: the main interpreter's pi([V|L], E) clauses bind V to [] first").
documented(c_atomic, main, ['say(x)', 'say(y)', 'say(z)'], ended,
           "atomic(E) pushes atomic(E2) on top of the action it made, a history the main cycle has no clause for").
documented(c_rpi, main, ['say(2)'], ended,
           "rpi/3 calls rdomain/2, which calls shuffle/2, which SWI-Prolog does not have").
documented(c_rpi_sort, main, ['say(blue)'], ended,
           "rpi((V, Sort), E) goes through rdomain/2 and shuffle/2, which SWI-Prolog does not have").
documented(c_all_atom, main, ['say(no)'], ended,
           "eval_bat has no clause for all(V, P) with an atom V: it calls the Prolog predicate all/2").
documented(c_search_message_empty, main, ['say(after)'], ended,
           "final(search(E, M)) only holds when M is unbound, and trans(search(E, M)) needs a step, so search([], M) blocks").
documented(c_wait, main, ['say(a)', 'say(b)'], ended,
           "wait is a meta action, yet the main interpreter sends it to the environment for execution like a domain action").
documented(c_abort, main, ['say(a)'], no_execution,
           "abort is documented to abort the execution, yet the main interpreter sends it to the environment as an action and goes on").
documented(c_abort_process, main, ['say(stopped)'], ended,
           "abort(P) records e(P, false) in the history, which the main cycle then sends to the environment as if it were an action").
documented(until_fire, main, ['goto(2)', 'goto(1)', 'goto(2)', 'goto(1)', 'goto(2)', 'extinguish'], ended,
           "a stop_interrupts inside an interrupt retracts interrupts_running, so the stop_interrupts prioritized_interrupts/1 puts last can neither step nor end").
documented(b_some_sort, main, ['say(work_left)', 'take(red)', 'paint(chair,red)', 'paint(table,red)', 'say(all_done)'], ended,
           "holds(some(V, P)) is tried before holds(some((V, Sort), P)), so the sort form substitutes nothing").
documented(b_all_sort, main, ['say(not_all)'], ended,
           "holds(all((V, Sort), P)) rewrites to neg(some(V, Sort), neg(P)), a neg/2 nothing defines").
documented(s_case, main, ['look', 'say(enter)', 'say(done)'], ended,
           "case/2 reads the outcome with sensed/3, which looks for e(Fluent, V) while eval_bat records e(Action, V)").
