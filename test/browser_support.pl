:- module(browser_support,
          [ browser_ready/1,            % +What
            browser_script_status/3     % +Script, +URL, -Status
          ]).

/** <module> Running the explorer's browser scripts (test/e2e/) from plunit

The browser tests run `node test/e2e/SCRIPT URL` against a server the test
started.  They need Chromium and playwright-core (test/e2e/setup.sh
installs them); without them a test unit is skipped with a warning,
except in CI (`CI=true`), where it must run and fails loudly.
*/

:- use_module(library(process)).
:- use_module(library(readutil)).

%!  browser_ready(+What:string) is semidet.
%
%   True when the browser tests can run, or when in CI (where a missing
%   browser must fail them); else warn that the browser test What is
%   skipped, and fail.

browser_ready(What) :-
    (   browser_missing(Why)
    ->  (   getenv('CI', true)
        ->  true                        % run, and fail loudly
        ;   print_message(warning,
                          format("Browser test ~w SKIPPED: ~w (run test/e2e/setup.sh)",
                                 [What, Why])),
            fail
        )
    ;   true
    ).

browser_missing('/usr/bin/chromium is not installed') :-
    \+ exists_file('/usr/bin/chromium').
browser_missing('playwright-core is not installed in test/e2e/node_modules') :-
    e2e_dir(Dir),
    directory_file_path(Dir, 'node_modules/playwright-core/package.json', F),
    \+ exists_file(F).
browser_missing('node is not installed') :-
    \+ absolute_file_name(path(node), _, [access(execute), file_errors(fail)]).

e2e_dir(Dir) :-
    module_property(browser_support, file(File)),
    file_directory_name(File, TestDir),
    directory_file_path(TestDir, e2e, Dir).

%!  browser_script_status(+Script:atom, +URL:atom, -Status:integer) is det.
%
%   Run `node test/e2e/Script URL`; Status is its exit status.  What it
%   printed goes to user_error when it failed.

browser_script_status(Script, URL, Status) :-
    e2e_dir(Dir),
    directory_file_path(Dir, Script, Path),
    process_create(path(node), [Path, URL],
                   [ stdout(pipe(Out)), stderr(pipe(Err)), process(Pid) ]),
    read_string(Out, _, Output),
    read_string(Err, _, Errors),
    close(Out),
    close(Err),
    process_wait(Pid, exit(Status)),
    (   Status =:= 0
    ->  true
    ;   format(user_error, "~s~s", [Output, Errors])
    ).
