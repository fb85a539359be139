//! Work off the UI thread, newest request winning: a background thread with a one-slot
//! mailbox. Submitting replaces any request not yet started (or merges with it), so a
//! dragged slider never queues up stale rebuilds, and the UI polls for results without
//! blocking. In the browser, which has no threads here, the request runs at the next
//! poll instead, on the page's thread, with the same newest-wins mailbox.

#[cfg(target_arch = "wasm32")]
pub(crate) use inline::Latest;
#[cfg(not(target_arch = "wasm32"))]
pub(crate) use threaded::Latest;

#[cfg(not(target_arch = "wasm32"))]
mod threaded {
    use std::sync::mpsc::{Receiver, Sender, channel};
    use std::sync::{Arc, Condvar, Mutex};
    use std::thread::JoinHandle;

    struct Mailbox<In> {
        request: Option<In>,
        quit: bool,
    }

    /// A thread that runs `f` on the newest submitted input.
    pub(crate) struct Latest<In, Out> {
        mailbox: Arc<(Mutex<Mailbox<In>>, Condvar)>,
        results: Receiver<Out>,
        thread: Option<JoinHandle<()>>,
        /// Requests submitted whose result has not been taken yet.
        in_flight: usize,
    }

    impl<In: Send + 'static, Out: Send + 'static> Latest<In, Out> {
        pub(crate) fn spawn(name: &str, mut f: impl FnMut(In) -> Out + Send + 'static) -> Self {
            let mailbox = Arc::new((
                Mutex::new(Mailbox {
                    request: None,
                    quit: false,
                }),
                Condvar::new(),
            ));
            let (tx, results): (Sender<Out>, Receiver<Out>) = channel();
            let mb = mailbox.clone();
            let thread = std::thread::Builder::new()
                .name(name.into())
                .spawn(move || {
                    loop {
                        let input = {
                            let (lock, cv) = &*mb;
                            let mut m = lock.lock().unwrap();
                            while m.request.is_none() && !m.quit {
                                m = cv.wait(m).unwrap();
                            }
                            if m.quit {
                                return;
                            }
                            m.request.take().unwrap()
                        };
                        if tx.send(f(input)).is_err() {
                            return;
                        }
                    }
                })
                .expect("spawn worker thread");
            Latest {
                mailbox,
                results,
                thread: Some(thread),
                in_flight: 0,
            }
        }

        /// Submits `input`, replacing a request that has not started; `merge(old, new)`
        /// combines them when one is waiting.
        pub(crate) fn submit_merged(&mut self, input: In, merge: impl FnOnce(In, In) -> In) {
            let (lock, cv) = &*self.mailbox;
            let mut m = lock.lock().unwrap();
            match m.request.take() {
                Some(old) => m.request = Some(merge(old, input)),
                None => {
                    m.request = Some(input);
                    self.in_flight += 1;
                }
            }
            cv.notify_one();
        }

        /// Submits `input`, replacing a request that has not started.
        pub(crate) fn submit(&mut self, input: In) {
            self.submit_merged(input, |_, new| new);
        }

        /// Whether a submitted request has not delivered its result yet.
        pub(crate) fn busy(&self) -> bool {
            self.in_flight > 0
        }

        /// The newest finished result, if any (older ones are dropped).
        pub(crate) fn poll(&mut self) -> Option<Out> {
            let mut last = None;
            while let Ok(out) = self.results.try_recv() {
                self.in_flight = self.in_flight.saturating_sub(1);
                last = Some(out);
            }
            last
        }

        /// Waits for the result of every request submitted so far; the newest one.
        #[cfg(test)]
        pub(crate) fn wait(&mut self) -> Option<Out> {
            let mut last = None;
            while self.in_flight > 0 {
                match self.results.recv() {
                    Ok(out) => {
                        self.in_flight -= 1;
                        last = Some(out);
                    }
                    Err(_) => break,
                }
            }
            last
        }
    }

    impl<In, Out> Drop for Latest<In, Out> {
        fn drop(&mut self) {
            {
                let (lock, cv) = &*self.mailbox;
                let mut m = lock.lock().unwrap_or_else(|e| e.into_inner());
                m.quit = true;
                cv.notify_all();
            }
            if let Some(t) = self.thread.take() {
                let _ = t.join();
            }
        }
    }
}

#[cfg(target_arch = "wasm32")]
mod inline {
    /// `f` run on the newest submitted input at the next [`Latest::poll`].
    pub(crate) struct Latest<In, Out> {
        f: Box<dyn FnMut(In) -> Out>,
        request: Option<In>,
    }

    impl<In: 'static, Out: 'static> Latest<In, Out> {
        pub(crate) fn spawn(_name: &str, f: impl FnMut(In) -> Out + 'static) -> Self {
            Latest {
                f: Box::new(f),
                request: None,
            }
        }

        pub(crate) fn submit_merged(&mut self, input: In, merge: impl FnOnce(In, In) -> In) {
            self.request = Some(match self.request.take() {
                Some(old) => merge(old, input),
                None => input,
            });
        }

        pub(crate) fn submit(&mut self, input: In) {
            self.request = Some(input);
        }

        pub(crate) fn busy(&self) -> bool {
            self.request.is_some()
        }

        pub(crate) fn poll(&mut self) -> Option<Out> {
            self.request.take().map(&mut self.f)
        }
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;
    use std::sync::mpsc::{Receiver, Sender, channel};

    /// A worker that reports each input it starts on and then waits to be let go, so a
    /// test decides what is running when (no sleeps).
    fn gated<T: Send + Clone + 'static>() -> (Latest<T, T>, Receiver<T>, Sender<()>) {
        let (started_tx, started) = channel();
        let (go, go_rx) = channel::<()>();
        let w = Latest::spawn("test", move |x: T| {
            started_tx.send(x.clone()).unwrap();
            go_rx.recv().unwrap();
            x
        });
        (w, started, go)
    }

    #[test]
    fn newest_request_wins_and_results_arrive() {
        let (mut w, started, go) = gated::<u32>();
        w.submit(1);
        assert_eq!(started.recv().unwrap(), 1);
        for x in 2..10 {
            w.submit(x); // each replaces the last waiting one
        }
        assert!(w.busy());
        go.send(()).unwrap();
        assert_eq!(
            started.recv().unwrap(),
            9,
            "only the newest waiting request runs"
        );
        go.send(()).unwrap();
        assert_eq!(w.wait(), Some(9));
        assert!(!w.busy());
        assert_eq!(w.poll(), None);
    }

    #[test]
    fn waiting_requests_merge() {
        let (mut w, started, go) = gated::<Vec<u32>>();
        w.submit(vec![0]);
        assert_eq!(started.recv().unwrap(), vec![0]);
        let merge = |mut a: Vec<u32>, b: Vec<u32>| {
            a.extend(b);
            a
        };
        w.submit_merged(vec![1], merge);
        w.submit_merged(vec![2], merge);
        go.send(()).unwrap();
        assert_eq!(started.recv().unwrap(), vec![1, 2]);
        go.send(()).unwrap();
        assert_eq!(w.wait(), Some(vec![1, 2]));
    }
}
